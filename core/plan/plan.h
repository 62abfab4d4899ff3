// Plan: what a mission returns and what every exporter writes. A list of waypoints a glider can
// fly, the legs between them, and when it arrives.
//
// Forecast missions are geographic: `lon_lat` is WGS84 in decimal degrees, `local` the same point
// in metres of the mission's LocalFrame, and times are seconds since the Unix epoch. Missions over
// an analytic field (the meandering jet) are not: `lon_lat` then carries the field's own x and y,
// equal to `local`, and times are the field's dimensionless time. Exporters that write lon/lat
// refuse a plan that is not geographic.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/common/termination.h"
#include "core/common/vec2.h"
#include "core/geo/local_frame.h"

namespace zermelo::core {

struct PlanWaypoint {
  LonLat lon_lat;             // WGS84 degrees; the field's x, y when the plan is not geographic
  Vec2 local = Vec2::Zero();  // in the field's planar frame (metres for forecasts)
  double time = 0.0;          // arrival here; the departure time for the first waypoint
  bool is_goal = false;       // one of the mission's goals (the last waypoint always is)
};

// The straight leg from waypoints[k] to waypoints[k + 1], as flown through the field.
struct PlanLeg {
  double duration = 0.0;     // time units of the plan (s for forecasts)
  double distance = 0.0;     // over ground, in the planar frame's unit (m for forecasts)
  double heading_deg = 0.0;  // mean heading to steer through the water, clockwise from north
  double course_deg = 0.0;   // course over ground, clockwise from north
  Vec2 mean_current = Vec2::Zero();  // (east, north), time-averaged over the leg (m/s)
};

struct PlanStats {
  std::size_t searches = 0;            // graph searches run for this plan
  std::size_t graph_waypoints = 0;     // waypoints of the graph path, before smoothing
  std::size_t smoothed_waypoints = 0;  // after smoothing (0 when not smoothed)
  std::size_t refined_waypoints = 0;   // after refinement (0 when not refined)
  double graph_travel_time = 0.0;      // of the graph path
  double smoothed_travel_time = 0.0;   // after smoothing (0 when not smoothed)
  double refined_travel_time = 0.0;    // after refinement (0 when not refined)
  // The optimal-control optimum's travel time, summed over the legs (each leaving when the plan's
  // previous leg arrives): set only when the refinement's solver converged on every leg
  // (core/route/refinement.h). No plan of straight legs beats it; the plan's own time is within
  // a fraction of a percent of it when the control route was used.
  std::optional<double> optimal_control_travel_time;
  // Per leg, what became of the refinement's optimal-control seed (ControlSeedName: "used",
  // "not-faster", "not-converged", "blocked", "unflyable", "off"); empty when not refined.
  std::vector<std::string> refinement_control;
  std::uint64_t cost_function_calls = 0;  // CFC over every search
  std::uint64_t current_model_calls = 0;  // CMC over every search
  std::uint64_t settled_vertices = 0;
  double wall_s = 0.0;
  bool zermelo_fallback = false;  // a search's Zermelo pruning left the goal unreached
  // Why planning ended, and in which stage (the one that was cut short, or the last one run).
  Termination termination = Termination::kCompleted;
  MissionStage termination_stage = MissionStage::kSearching;
};

struct Plan {
  bool geographic = true;
  std::string field;                    // the forecast's id or file name, or the analytic field
  double speed = 0.0;                   // through the water (m/s for forecasts)
  std::vector<PlanWaypoint> waypoints;  // the start first, the last goal last
  std::vector<PlanLeg> legs;            // waypoints.size() - 1 of them
  double depart_time = 0.0;
  double travel_time = 0.0;  // arrival at the last goal minus depart_time
  // e.g. the last forecast step held from a given time, a dive below the deepest level
  std::vector<std::string> warnings;
  PlanStats stats;

  double arrival_time() const { return depart_time + travel_time; }
};

}  // namespace zermelo::core
