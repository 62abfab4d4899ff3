// Flying a polyline of straight legs through a time-varying field, honestly: each leg is held at
// constant speed through the water and timed by EdgeCost, exactly as the searches time their edges.
//
// A leg is infeasible when the vehicle cannot hold its line somewhere (EdgeCost), when it touches
// an obstacle, when one of its ends lies outside field->Domain(), or when it arrives after
// field->Span().end (the search's own rule: it never keeps an arrival past the end of the span).
// The smoother and the refiner only ever judge a route by these times.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "core/common/status.h"
#include "core/common/vec2.h"
#include "core/cost/edge_cost.h"
#include "core/field/current_field.h"
#include "core/graph/obstacles.h"
#include "core/plan/plan.h"

namespace zermelo::core {

// What flying straight legs needs. The field and obstacles outlive the calls.
struct FlightContext {
  const CurrentField* field = nullptr;
  const ObstacleMap* obstacles = nullptr;  // optional: a leg touching an obstacle is infeasible
  EdgeCostOptions cost;                    // speed through the water and integration tolerance
  double depth_m = 0.0;
};

// INVALID_ARGUMENT naming the field: no field, bad cost options, a negative or non-finite depth.
Status ValidateFlightContext(const FlightContext& context);

// Arrival times at every point of `points` (times[0] == depart_time), flying each straight leg
// with EdgeCost; nullopt when a leg is infeasible, blocked, or arrives after field->Span().end.
// `context` must be valid (ValidateFlightContext); fewer than one point gives nullopt.
std::optional<std::vector<double>> FlyPolyline(const std::vector<Vec2>& points, double depart_time,
                                               const FlightContext& context);

// Leg descriptions for the Plan (core/plan/plan.h): duration, distance, mean heading to steer
// through the water and course over ground (clockwise from +y = north, degrees in [0, 360)), and
// the time-averaged current, integrated along each leg (the planar frame's x is east and y north).
// The mean heading is the direction of the time-averaged velocity through the water,
// (distance * e - integral of the current dt) / duration. INVALID_ARGUMENT for a bad context, fewer
// than 2 points or non-finite input, or a leg that cannot be flown (naming the leg); OUT_OF_RANGE
// for a point outside the field's domain or an arrival after the end of its span.
Result<std::vector<PlanLeg>> DescribeLegs(const std::vector<Vec2>& points, double depart_time,
                                          const FlightContext& context);

// The flights of one smoothing or refinement run, counting its legs (CFC) and current model calls.
// Not thread-safe: each run owns one.
class LegFlyer {
 public:
  explicit LegFlyer(const FlightContext& context);

  // The time to fly a -> b leaving at t0, or nullopt when the leg is infeasible (see above) or
  // takes longer than max_time.
  std::optional<double> FlyLeg(const Vec2& a, const Vec2& b, double t0,
                               double max_time = EdgeCost::kNoTimeLimit);
  // Arrival times at points[first..] leaving points[first] at t_first; times[k] is the arrival at
  // points[first + k]. nullopt when a leg is infeasible.
  std::optional<std::vector<double>> FlyFrom(const std::vector<Vec2>& points, std::size_t first,
                                             double t_first);
  // Only the arrival at points.back(), leaving points[first] at t_first; +inf when infeasible.
  double ArrivalFrom(const std::vector<Vec2>& points, std::size_t first, double t_first);

  std::uint64_t legs_flown() const { return cost_.calls(); }
  std::uint64_t current_model_calls() const { return probe_.calls(); }

 private:
  const FlightContext& context_;
  Box domain_;
  double time_end_;
  FieldProbe probe_;
  EdgeCost cost_;
};

}  // namespace zermelo::core
