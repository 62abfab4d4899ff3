// Homing: how a glider that cannot hold its planned leg still reaches the waypoint, as a Slocum
// does (it steers to its next waypoint, not along the line). At each moment it takes the
// track-holding (Zermelo) heading on the line from where it is to the waypoint when that needs a
// crab of at most 60 degrees; where the current across the line is stronger it holds that largest
// crab and is set off the line, steering back as the bearing from its new position turns. Its
// position is integrated through the field until it is within capture_radius of the waypoint.
//
// It cannot reach the waypoint when it runs past max_time, leaves the field's Domain() or Span(),
// or a step's segment touches an obstacle (SegmentBlocked). Lengths and times are the field's
// planar units. Pure and thread-safe: the field and obstacles are only read.
#pragma once

#include <string_view>

#include "core/common/vec2.h"
#include "core/field/current_field.h"
#include "core/graph/obstacles.h"

namespace zermelo::core {

enum class HomingOutcome { kCaptured, kTimeCap, kLeftDomain, kLeftSpan, kBlocked };
std::string_view HomingOutcomeName(HomingOutcome outcome);  // "captured", "time cap", ...

struct HomingResult {
  HomingOutcome outcome = HomingOutcome::kCaptured;
  Vec2 position = Vec2::Zero();  // where it is captured (or where it failed)
  double time = 0.0;             // the time then
};

struct HomingProblem {
  const CurrentField* field = nullptr;
  const ObstacleMap* obstacles = nullptr;  // optional
  double speed = 0.0;                      // through the water, > 0
  double depth_m = 0.0;
  double capture_radius = 100.0;  // > 0
};

// Homes from `from` at time t0 to `waypoint`, giving up after max_time.
HomingResult Home(const HomingProblem& problem, const Vec2& from, const Vec2& waypoint, double t0,
                  double max_time);

// The heading velocity through the water (speed `speed`) from p toward `waypoint` in current w:
// the crab into the current's component across the line that cancels it, limited to 60 degrees off
// the bearing (continuous in w and p, away from the waypoint itself).
Vec2 HomingHeading(const Vec2& p, const Vec2& waypoint, const Vec2& w, double speed);

}  // namespace zermelo::core
