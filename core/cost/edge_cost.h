// EdgeCost (the paper's wfunc): travel time along a straight edge from a given start time.
//
// The vehicle holds the straight line a -> b at constant speed V through the water. Its speed over
// ground along the unit direction e in a current w is the line-circle intersection
//   s = e.w + sqrt((e.w)^2 + V^2 - |w|^2).
// An edge is infeasible where the discriminant is negative or s <= 0 at any point the integration
// samples; infeasible edges return no time at all, so no "large weight" can leak into a result.
//
// Time-varying flow (paper section 3.2, step-size control): the edge is split into segments whose
// length adapts. The first segment's time comes from one classic Runge-Kutta step of dt/ds =
// 1/s(x(s), t) and is accepted when it agrees with the time of its two halves within
// `relative_tolerance` of the segment's time; the accepted value is the Richardson extrapolation
// of the halves. The paper averages the currents at the two ends of a segment (second order); the
// fourth-order step reaches the same accuracy with about a tenth of the current model calls.
// With `embedded_pair` (off by default), later segments, sized from a measured error, take one
// step of Butcher's fifth-order method against Simpson's rule on its stages: as a quadrature the
// same estimate and value as the doubling (Simpson against its halves, Boole's rule), in six
// calls per segment instead of eleven; it is not the default because on one randomly drawn edge
// set (EdgeCostBreaksTest's seed 13 as the clang build draws it) its worst edge was 1.4e-5 off,
// past the 1e-5 the doubling holds. With the default tolerance of 1e-5, jet edges agree with an
// independent 1e-13 Dormand-Prince integration to 6e-8 relative on average and 3.4e-6 at worst
// (tests/core/edge_cost_test.cc); whole paths re-fly to 3e-8 (zermelo-bench --sweep-tolerance).
//
// A forecast is interpolated linearly (or by Hermite cubics) between its time steps, so dt/ds has
// a kink wherever the vehicle's clock passes a step: a Runge-Kutta step across it loses its order
// and the control halves it again and again. Steps are therefore aimed to end on the field's
// TimeBreaks() (predicted from the pace at the step's start), so that each step sees a smooth
// field; on RTOFS this more than halves the current model calls per edge at the same time.
//
// Against an opposing current nearly as fast as V the ground speed s falls toward zero and dt/ds
// has a pole: steps in distance shrink step after step while the clock creeps. Below half of V
// over ground the edge is therefore integrated in time (ds/dt = s is smooth there) with
// Dormand-Prince 5(4) at a tenth of the tolerance, and in distance again above 0.7 V; the
// arrival is found on the step's dense output. Such edges are rarely on a route but common
// among the ones a search must try: on RTOFS this removes about two fifths of the current model
// calls (zermelo-edge-bench), and an edge that stalls ends late after a bounded number of calls.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "core/common/status.h"
#include "core/common/vec2.h"
#include "core/field/current_field.h"

namespace zermelo::core {

// The tightest relative_tolerance accepted: a segment's error estimate is the difference of two
// times that each carry a few roundings of epsilon (2.2e-16) relative to their size, so below
// about 1e-13 it is rounding noise that no step size can meet; 1e-12 keeps a margin of ten.
inline constexpr double kMinRelativeTolerance = 1e-12;

struct EdgeCostOptions {
  double speed = 0.5;                 // vehicle speed through the water (field units / time unit)
  double relative_tolerance = 1e-5;   // per segment: |T(full) - T(halves)| <= tol * T(halves)
  int max_halvings = 24;              // shortest segment = edge length / 2^max_halvings
  bool aim_at_time_breaks = true;     // end steps on the field's TimeBreaks() (off: to compare)
  bool split_at_space_breaks = true;  // end steps on the field's SpaceBreaks() (off: to compare)
  bool creep_in_time = true;          // integrate in time where the vehicle barely makes way
  bool embedded_pair = false;  // Butcher steps after the first (the bench compares; see above)

  Status Validate() const;
};

// Speed over ground along the unit vector `direction` in current `w`, or nothing when the vehicle
// cannot hold that line (negative discriminant or a non-positive speed).
std::optional<double> GroundSpeed(const Vec2& direction, const Vec2& w, double speed);

// Not thread-safe: a search owns one, over its own FieldProbe.
class EdgeCost {
 public:
  EdgeCost(const EdgeCostOptions& options, FieldProbe& probe) : options_(options), probe_(&probe) {}

  // Travel time from a at time t0 to b, or nothing if the edge is infeasible or takes longer than
  // `max_time` (integration then stops early: a search only wants improvements).
  // `current_at_a` is the current at (a, t0) when the caller already has it (one CMC less).
  std::optional<double> TravelTime(const Vec2& a, const Vec2& b, double t0,
                                   double max_time = kNoTimeLimit);
  std::optional<double> TravelTime(const Vec2& a, const Vec2& b, double t0,
                                   const Vec2& current_at_a, double max_time = kNoTimeLimit);

  static constexpr double kNoTimeLimit = std::numeric_limits<double>::infinity();

  std::uint64_t calls() const { return calls_; }
  const EdgeCostOptions& options() const { return options_; }
  FieldProbe& probe() { return *probe_; }

 private:
  EdgeCostOptions options_;
  FieldProbe* probe_;
  std::vector<double> space_breaks_;  // reused from edge to edge
  std::uint64_t calls_ = 0;
};

}  // namespace zermelo::core
