#include "plan/forecast_output.h"

#include <cmath>
#include <iomanip>
#include <string>
#include <vector>

#include "core/common/utc_time.h"

namespace zermelo::plan {
namespace {

using nlohmann::ordered_json;

bool Reached(const core::SearchResult& result) {
  return result.outcome == core::SearchOutcome::kReached;
}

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

// The waypoint's position in degrees: the mission's own start and goal at the ends (not their
// round trip through the local frame), the projection of the graph vertex elsewhere.
core::LonLat WaypointLonLat(const ForecastSetup& setup, const std::vector<core::PathPoint>& path,
                            std::size_t n) {
  if (n == 0) return setup.start;
  if (n + 1 == path.size()) return setup.goal;
  return setup.field->frame().ToGeographic(path[n].position);
}

}  // namespace

ordered_json ForecastPlanToJson(const ForecastSetup& setup, const core::SearchResult& result) {
  const core::SearchProblem& problem = setup.problem;
  ordered_json plan;
  plan["method"] = std::string(core::SearchMethodName(setup.options.method));
  plan["forecast"] = ForecastJson(setup);
  plan["start"] = LonLatJson(setup.start);
  plan["goal"] = LonLatJson(setup.goal);
  plan["depart"] = core::FormatRfc3339(problem.depart_time);
  plan["speed"] = problem.cost.speed;
  plan["grid_m"] = setup.graph->spacing();
  plan["sectors"] = setup.graph->sectors();
  plan["dive"] = setup.dive ? ordered_json{{"climb_to_m", setup.dive->climb_to_m},
                                           {"dive_to_m", setup.dive->dive_to_m}}
                            : ordered_json(nullptr);
  plan["tolerance"] = problem.cost.relative_tolerance;
  plan["outcome"] = std::string(core::SearchOutcomeName(result.outcome));
  const bool reached = Reached(result);
  plan["travel_time"] = reached ? ordered_json(result.travel_time) : ordered_json(nullptr);
  plan["arrival"] =
      reached ? ordered_json(core::FormatRfc3339(problem.depart_time + result.travel_time))
              : ordered_json(nullptr);
  ordered_json waypoints = ordered_json::array();
  for (std::size_t n = 0; n < result.path.size(); ++n) {
    const core::PathPoint& point = result.path[n];
    const core::LonLat ll = WaypointLonLat(setup, result.path, n);
    waypoints.push_back({{"lon", ll.lon_deg},
                         {"lat", ll.lat_deg},
                         {"time", core::FormatRfc3339(point.time)},
                         {"x_m", point.position.x()},
                         {"y_m", point.position.y()},
                         {"t", point.time}});
  }
  plan["waypoints"] = std::move(waypoints);
  plan["stats"] = {{"cfc", result.stats.cost_function_calls},
                   {"cmc", result.stats.current_model_calls},
                   {"settled", result.stats.settled_vertices},
                   {"wall_s", result.stats.wall_s},
                   {"zermelo_fallback", result.stats.zermelo_fallback}};
  return plan;
}

void WriteForecastPlanTable(std::ostream& out, const ForecastSetup& setup,
                            const core::SearchResult& result) {
  const std::ios_base::fmtflags flags = out.flags();
  const std::streamsize precision = out.precision();
  out << std::setw(4) << "#" << std::setw(13) << "lon" << std::setw(12) << "lat"
      << "  "
      << "arrival (UTC)" << '\n';
  out << std::fixed << std::setprecision(5);
  for (std::size_t n = 0; n < result.path.size(); ++n) {
    const core::PathPoint& point = result.path[n];
    const core::LonLat ll = WaypointLonLat(setup, result.path, n);
    out << std::setw(4) << n << std::setw(13) << ll.lon_deg << std::setw(12) << ll.lat_deg << "  "
        << core::FormatRfc3339(std::round(point.time)) << '\n';
  }
  out << "outcome " << core::SearchOutcomeName(result.outcome);
  if (Reached(result)) {
    out << ", travel time " << std::setprecision(2) << result.travel_time / 3600.0 << " h, ETA "
        << core::FormatRfc3339(std::round(setup.problem.depart_time + result.travel_time));
  }
  out << ", CFC " << result.stats.cost_function_calls << ", CMC "
      << result.stats.current_model_calls << ", wall " << std::setprecision(3)
      << result.stats.wall_s << " s\n";
  out.flags(flags);
  out.precision(precision);
}

}  // namespace zermelo::plan
