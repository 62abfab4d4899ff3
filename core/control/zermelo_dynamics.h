// Zermelo's navigation problem: the vehicle's motion and the optimal heading law.
//
// Heading theta is counter-clockwise from +x. With current (u, v) and speed V through the water:
//   dx/dt = u + V cos theta,  dy/dt = v + V sin theta,
//   dtheta/dt = -u_y cos^2 theta + (u_x - v_y) cos theta sin theta + v_x sin^2 theta.
#pragma once

#include <cmath>

#include "core/field/current_field.h"

namespace zermelo::core {

// The optimal heading's rate of turn for the local velocity gradient.
inline double ZermeloHeadingRate(double theta, const VelocityGradient& g) {
  const double c = std::cos(theta);
  const double s = std::sin(theta);
  return -g.u_y * c * c + (g.u_x - g.v_y) * c * s + g.v_x * s * s;
}

struct NavigationState {
  Vec2 position = Vec2::Zero();
  double heading_rad = 0.0;
};

struct NavigationRate {
  Vec2 velocity = Vec2::Zero();  // over ground
  double heading_rate = 0.0;
};

inline NavigationRate ZermeloRate(const NavigationState& state, const CurrentSample& current,
                                  double speed) {
  const double theta = state.heading_rad;
  return {current.velocity + speed * Vec2(std::cos(theta), std::sin(theta)),
          ZermeloHeadingRate(theta, current.gradient)};
}

}  // namespace zermelo::core
