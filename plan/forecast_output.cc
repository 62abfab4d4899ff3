#include "plan/forecast_output.h"

#include <cmath>
#include <iomanip>
#include <string>
#include <vector>

#include "core/common/utc_time.h"
#include "plan/mission_output.h"

namespace zermelo::plan {
namespace {

using nlohmann::ordered_json;

ordered_json LonLatJson(const core::LonLat& p) {
  return {{"lon", p.lon_deg}, {"lat", p.lat_deg}};
}

ordered_json ForecastJson(const ForecastSetup& setup) {
  const core::GriddedCurrentField& field = *setup.field;
  const core::InterpolationOptions& interpolation = field.interpolation();
  return {{"path", setup.path},
          {"grid", core::IsCurvilinear(setup.forecast) ? "curvilinear" : "regular"},
          {"nx", field.n_x()},
          {"ny", field.n_y()},
          {"depths", core::DepthLevels(setup.forecast).size()},
          {"times", core::TimeSteps(setup.forecast).size()},
          {"bytes", core::BytesHeld(setup.forecast) + field.BytesHeld()},
          {"load_s", setup.load_s},
          {"interpolation",
           {{"space", std::string(core::SpaceSchemeName(interpolation.space))},
            {"depth", std::string(core::AxisSchemeName(interpolation.depth))},
            {"time", std::string(core::AxisSchemeName(interpolation.time))}}}};
}

}  // namespace

ordered_json ForecastPlanToJson(const ForecastSetup& setup, const core::MissionRequest& request,
                                const core::MissionResult& result) {
  const core::SearchProblem& problem = setup.problem;
  ordered_json plan;
  plan["method"] = std::string(core::SearchMethodName(setup.options.method));
  plan["forecast"] = ForecastJson(setup);
  plan["start"] = LonLatJson(setup.start);
  plan["goal"] = LonLatJson({request.goals.back().x(), request.goals.back().y()});
  plan["goals"] = ordered_json::array();
  for (const core::Vec2& g : request.goals) plan["goals"].push_back(LonLatJson({g.x(), g.y()}));
  plan["depart"] = core::FormatRfc3339(result.plan.depart_time);
  plan["speed"] = problem.cost.speed;
  plan["grid_m"] = setup.graph->spacing();
  plan["sectors"] = setup.graph->sectors();
  plan["dive"] = setup.dive ? ordered_json{{"climb_to_m", setup.dive->climb_to_m},
                                           {"dive_to_m", setup.dive->dive_to_m}}
                            : ordered_json(nullptr);
  plan["tolerance"] = problem.cost.relative_tolerance;
  plan["smooth"] = request.smooth;
  plan["refine"] = request.refine;
  plan["corridor_m"] =
      request.corridor_width ? ordered_json(*request.corridor_width) : ordered_json(nullptr);
  plan["beyond_forecast"] = std::string(core::BeyondForecastName(request.beyond_forecast));
  AddMissionJson(plan, result);
  return plan;
}

}  // namespace zermelo::plan
