#include "plan/plan_output.h"

#include <string>

#include "plan/mission_output.h"

namespace zermelo::plan {

nlohmann::ordered_json PlanToJson(const PlanSetup& setup, const core::MissionRequest& request,
                                  const core::MissionResult& result) {
  const core::SearchProblem& problem = setup.problem;
  nlohmann::ordered_json plan;
  plan["method"] = std::string(core::SearchMethodName(setup.options.method));
  plan["field"] = setup.field_spec;
  plan["start"] = {{"x", request.start.x()}, {"y", request.start.y()}};
  plan["goal"] = {{"x", request.goals.back().x()}, {"y", request.goals.back().y()}};
  plan["goals"] = nlohmann::ordered_json::array();
  for (const core::Vec2& g : request.goals) plan["goals"].push_back({{"x", g.x()}, {"y", g.y()}});
  plan["t0"] = problem.depart_time;
  plan["grid"] = setup.graph->spacing();
  plan["sectors"] = setup.graph->sectors();
  plan["speed"] = problem.cost.speed;
  plan["tolerance"] = problem.cost.relative_tolerance;
  plan["smooth"] = request.smooth;
  plan["refine"] = request.refine;
  plan["corridor"] = request.corridor_width ? nlohmann::ordered_json(*request.corridor_width)
                                            : nlohmann::ordered_json(nullptr);
  AddMissionJson(plan, result);
  return plan;
}

}  // namespace zermelo::plan
