// CAL-OPTDIR of the ZTVE search: the optimal course over ground at the end of an edge.
//
// From the middle of the edge p -> u, with the heading that holds the edge there, integrate
// Zermelo's heading equation (classic RK4) up to the arrival time at u; the course over ground
// at u is the direction of V (cos theta, sin theta) + w_u.
#pragma once

#include <optional>

#include "core/common/vec2.h"
#include "core/field/current_field.h"

namespace zermelo::core {

struct ZermeloCourseInput {
  Vec2 from;           // p
  double from_time;    // d[p]
  Vec2 to;             // u
  double to_time;      // d[u]
  Vec2 current_at_to;  // w(u, d[u])
  double speed;        // through the water
  int steps;           // RK4 steps
};

struct PredictedCourse {
  double course_rad = 0.0;              // over ground, counter-clockwise from +x
  Vec2 ground_velocity = Vec2::Zero();  // w(u) + V (cos theta, sin theta) at u
};

// The predicted course at u, or nothing when the vehicle cannot hold the edge at its middle (the
// caller then examines every successor).
std::optional<PredictedCourse> OptimalCourseAtEdgeEnd(FieldProbe& probe,
                                                      const ZermeloCourseInput& input);

}  // namespace zermelo::core
