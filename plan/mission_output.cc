#include "plan/mission_output.h"

#include <cmath>
#include <iomanip>
#include <optional>
#include <sstream>

#include "core/common/utc_time.h"

namespace zermelo::plan {
namespace {

using nlohmann::ordered_json;

bool Geographic(const core::MissionResult& result) {
  return result.world && result.world->frame;
}

ordered_json WaypointJson(const core::PlanWaypoint& w, bool geographic) {
  if (!geographic) {
    return {{"x", w.local.x()}, {"y", w.local.y()}, {"t", w.time}, {"goal", w.is_goal}};
  }
  return {
      {"lon", w.lon_lat.lon_deg}, {"lat", w.lon_lat.lat_deg}, {"time", core::FormatRfc3339(w.time)},
      {"x_m", w.local.x()},       {"y_m", w.local.y()},       {"t", w.time},
      {"goal", w.is_goal}};
}

ordered_json LegJson(const core::PlanLeg& leg) {
  return {{"duration", leg.duration},
          {"distance", leg.distance},
          {"heading_deg", leg.heading_deg},
          {"course_deg", leg.course_deg},
          {"current_east", leg.mean_current.x()},
          {"current_north", leg.mean_current.y()}};
}

ordered_json SampleJson(const core::MissionResult& result, const core::DepartureSample& s) {
  return {{"depart", TimeJson(result, s.depart_time)},
          {"travel_time", s.travel_time ? ordered_json(*s.travel_time) : ordered_json(nullptr)},
          {"excluded", s.travel_time ? ordered_json(nullptr) : ordered_json(s.excluded_reason)}};
}

ordered_json DepartureJson(const core::MissionResult& result) {
  if (!result.departure) return nullptr;
  const core::DepartureResult& d = *result.departure;
  ordered_json samples = ordered_json::array();
  for (const core::DepartureSample& s : d.samples) samples.push_back(SampleJson(result, s));
  ordered_json refinements = ordered_json::array();
  for (const core::DepartureSample& s : d.refinements) refinements.push_back(SampleJson(result, s));
  return {{"best", TimeJson(result, d.best_depart_time)},
          {"best_travel_time", d.best_travel_time},
          {"samples", std::move(samples)},
          {"refinements", std::move(refinements)},
          {"searches", d.searches},
          {"samples_planned", d.samples_planned},
          {"termination", std::string(core::TerminationName(d.termination))}};
}

std::string FormatTime(const core::MissionResult& result, double t) {
  if (Geographic(result)) return core::FormatRfc3339(std::round(t));
  std::ostringstream text;
  text << std::fixed << std::setprecision(6) << t;
  return text.str();
}

// "travel times: graph 8.649322, smoothed 8.572543, refined 8.524450, optimal control 8.518128
// (seed used)", in hours for forecasts.
void WriteStageTimes(std::ostream& out, const core::MissionResult& result) {
  const core::PlanStats& stats = result.plan.stats;
  const bool geographic = Geographic(result);
  const auto time = [&](double t) {
    std::ostringstream text;
    text << std::fixed << std::setprecision(geographic ? 3 : 6) << (geographic ? t / 3600.0 : t)
         << (geographic ? " h" : "");
    return text.str();
  };
  out << "travel times: graph " << time(stats.graph_travel_time);
  if (stats.smoothed_waypoints > 0) out << ", smoothed " << time(stats.smoothed_travel_time);
  out << ", refined " << time(stats.refined_travel_time);
  if (stats.optimal_control_travel_time) {
    out << ", optimal control " << time(*stats.optimal_control_travel_time);
  }
  out << " (seed";
  for (std::size_t k = 0; k < stats.refinement_control.size(); ++k) {
    out << (k == 0 ? " " : ",") << stats.refinement_control[k];
  }
  out << ")\n";
}

}  // namespace

ordered_json TimeJson(const core::MissionResult& result, double t) {
  if (Geographic(result)) return core::FormatRfc3339(t);
  return t;
}

void AddMissionJson(ordered_json& out, const core::MissionResult& result) {
  const core::Plan& plan = result.plan;
  // An approximate plan is a plan too: every field is set, and `reason` says where it stopped.
  const bool reached = result.outcome != core::MissionOutcome::kUnreachable;
  const bool geographic = Geographic(result);
  out["outcome"] = std::string(core::MissionOutcomeName(result.outcome));
  out["reason"] = result.reason.empty() ? ordered_json(nullptr) : ordered_json(result.reason);
  out["termination"] = {
      {"reason", std::string(core::TerminationName(plan.stats.termination))},
      {"stage", std::string(core::MissionStageName(plan.stats.termination_stage))}};
  out["travel_time"] = reached ? ordered_json(plan.travel_time) : ordered_json(nullptr);
  if (geographic) {
    out["arrival"] = reached ? TimeJson(result, plan.arrival_time()) : ordered_json(nullptr);
  }
  out["warnings"] = plan.warnings;
  ordered_json waypoints = ordered_json::array();
  for (const core::PlanWaypoint& w : plan.waypoints) {
    waypoints.push_back(WaypointJson(w, geographic));
  }
  out["waypoints"] = std::move(waypoints);
  ordered_json legs = ordered_json::array();
  for (const core::PlanLeg& leg : plan.legs) legs.push_back(LegJson(leg));
  out["legs"] = std::move(legs);
  out["departure"] = DepartureJson(result);
  out["smoothing"] = {{"graph_waypoints", plan.stats.graph_waypoints},
                      {"graph_travel_time", plan.stats.graph_travel_time},
                      {"waypoints", plan.stats.smoothed_waypoints},
                      {"travel_time", plan.stats.smoothed_travel_time}};
  if (plan.stats.refinement_control.empty()) {
    out["refinement"] = nullptr;
  } else {
    const std::optional<double>& control = plan.stats.optimal_control_travel_time;
    out["refinement"] = {
        {"waypoints", plan.stats.refined_waypoints},
        {"travel_time", plan.stats.refined_travel_time},
        {"optimal_control_travel_time", control ? ordered_json(*control) : ordered_json(nullptr)},
        {"control", plan.stats.refinement_control}};
  }
  out["stats"] = {{"cfc", plan.stats.cost_function_calls},
                  {"cmc", plan.stats.current_model_calls},
                  {"settled", plan.stats.settled_vertices},
                  {"searches", plan.stats.searches},
                  {"wall_s", plan.stats.wall_s},
                  {"zermelo_fallback", plan.stats.zermelo_fallback}};
}

void WriteMissionTable(std::ostream& out, const core::MissionResult& result) {
  const std::ios_base::fmtflags flags = out.flags();
  const std::streamsize precision = out.precision();
  const core::Plan& plan = result.plan;
  const bool geographic = Geographic(result);
  out << std::setw(4) << "#" << std::setw(13) << (geographic ? "lon" : "x") << std::setw(12)
      << (geographic ? "lat" : "y") << "  " << std::setw(20) << std::left
      << (geographic ? "arrival (UTC)" : "t") << std::right << std::setw(9) << "heading" << '\n';
  out << std::fixed;
  for (std::size_t n = 0; n < plan.waypoints.size(); ++n) {
    const core::PlanWaypoint& w = plan.waypoints[n];
    out << std::setprecision(geographic ? 5 : 6) << std::setw(4) << n << std::setw(13)
        << w.lon_lat.lon_deg << std::setw(12) << w.lon_lat.lat_deg << "  " << std::setw(20)
        << std::left << FormatTime(result, w.time) << std::right;
    if (n > 0) out << std::setprecision(1) << std::setw(8) << plan.legs[n - 1].heading_deg << "°";
    if (w.is_goal && n + 1 < plan.waypoints.size()) out << "  (goal)";
    out << '\n';
  }
  out << "outcome " << core::MissionOutcomeName(result.outcome);
  if (result.outcome == core::MissionOutcome::kApproximate) {
    out << " (" << core::TerminationName(plan.stats.termination) << " during "
        << core::MissionStageName(plan.stats.termination_stage) << ": the route found until then)";
  }
  if (result.outcome != core::MissionOutcome::kUnreachable) {
    if (geographic) {
      out << ", travel time " << std::setprecision(2) << plan.travel_time / 3600.0 << " h, ETA "
          << FormatTime(result, plan.arrival_time());
    } else {
      out << ", travel time " << std::setprecision(6) << plan.travel_time;
    }
  } else {
    out << ", travel time -";
  }
  out << ", CFC " << plan.stats.cost_function_calls << ", CMC " << plan.stats.current_model_calls
      << ", wall " << std::setprecision(3) << plan.stats.wall_s << " s";
  if (plan.stats.zermelo_fallback) out << " (Zermelo pruning fell back to the full graph)";
  out << '\n';
  if (!plan.stats.refinement_control.empty()) WriteStageTimes(out, result);
  if (!result.reason.empty()) out << "reason: " << result.reason << '\n';
  for (const std::string& warning : plan.warnings) out << "warning: " << warning << '\n';
  if (result.departure) {
    const core::DepartureResult& d = *result.departure;
    out << "best departure " << FormatTime(result, d.best_depart_time) << " of " << d.samples.size()
        << " sampled";
    if (static_cast<int>(d.samples.size()) < d.samples_planned) {
      out << " (of " << d.samples_planned << ": cut short)";
    }
    out << ", " << d.searches << " searches\n";
  }
  out.flags(flags);
  out.precision(precision);
}

}  // namespace zermelo::plan
