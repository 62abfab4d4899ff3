#include "plan/plan_output.h"

#include <iomanip>

namespace zermelo::plan {
namespace {

using nlohmann::ordered_json;

ordered_json PointJson(const core::Vec2& p) {
  return {{"x", p.x()}, {"y", p.y()}};
}

ordered_json WaypointsJson(const std::vector<core::PathPoint>& path) {
  ordered_json waypoints = ordered_json::array();
  for (const core::PathPoint& point : path) {
    waypoints.push_back({{"x", point.position.x()}, {"y", point.position.y()}, {"t", point.time}});
  }
  return waypoints;
}

ordered_json StatsJson(const core::SearchStats& stats) {
  return {{"cfc", stats.cost_function_calls},
          {"cmc", stats.current_model_calls},
          {"settled", stats.settled_vertices},
          {"wall_s", stats.wall_s},
          {"zermelo_fallback", stats.zermelo_fallback}};
}

bool Reached(const core::SearchResult& result) {
  return result.outcome == core::SearchOutcome::kReached;
}

void WriteWaypointRows(std::ostream& out, const std::vector<core::PathPoint>& path) {
  out << std::setw(4) << "#" << std::setw(14) << "x" << std::setw(14) << "y" << std::setw(16) << "t"
      << '\n';
  int index = 0;
  for (const core::PathPoint& point : path) {
    out << std::setw(4) << index++ << std::setw(14) << point.position.x() << std::setw(14)
        << point.position.y() << std::setw(16) << point.time << '\n';
  }
}

}  // namespace

ordered_json PlanToJson(const PlanSetup& setup, const core::SearchResult& result) {
  const core::SearchProblem& problem = setup.problem;
  ordered_json plan;
  plan["method"] = std::string(core::SearchMethodName(setup.options.method));
  plan["field"] = setup.field_spec;
  plan["start"] = PointJson(problem.start);
  plan["goal"] = PointJson(problem.goal);
  plan["t0"] = problem.depart_time;
  plan["grid"] = setup.graph->spacing();
  plan["sectors"] = setup.graph->sectors();
  plan["speed"] = problem.cost.speed;
  plan["tolerance"] = problem.cost.relative_tolerance;
  plan["outcome"] = std::string(core::SearchOutcomeName(result.outcome));
  plan["travel_time"] = Reached(result) ? ordered_json(result.travel_time) : ordered_json(nullptr);
  plan["waypoints"] = WaypointsJson(result.path);
  plan["stats"] = StatsJson(result.stats);
  return plan;
}

void WritePlanTable(std::ostream& out, const core::SearchResult& result) {
  const std::ios_base::fmtflags flags = out.flags();
  const std::streamsize precision = out.precision();
  out << std::fixed << std::setprecision(6);
  WriteWaypointRows(out, result.path);
  out << "outcome " << core::SearchOutcomeName(result.outcome) << ", travel time ";
  if (Reached(result)) {
    out << result.travel_time;
  } else {
    out << "-";
  }
  out << ", CFC " << result.stats.cost_function_calls << ", CMC "
      << result.stats.current_model_calls << ", wall " << std::setprecision(4)
      << result.stats.wall_s << " s";
  if (result.stats.zermelo_fallback) out << " (Zermelo pruning fell back to the full graph)";
  out << '\n';
  out.flags(flags);
  out.precision(precision);
}

}  // namespace zermelo::plan
