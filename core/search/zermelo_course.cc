#include "core/search/zermelo_course.h"

#include <cmath>

#include "core/control/zermelo_dynamics.h"
#include "core/cost/edge_cost.h"

namespace zermelo::core {

std::optional<PredictedCourse> OptimalCourseAtEdgeEnd(FieldProbe& probe,
                                                      const ZermeloCourseInput& input) {
  const Vec2 delta = input.to - input.from;
  const double length = delta.norm();
  if (length == 0.0) return std::nullopt;
  const Vec2 direction = delta / length;
  const Vec2 middle = 0.5 * (input.from + input.to);
  const double t_middle = 0.5 * (input.from_time + input.to_time);

  CurrentSample sample = probe.VelocityAndGradient(middle, t_middle);
  const std::optional<double> ground = GroundSpeed(direction, sample.velocity, input.speed);
  if (!ground) return std::nullopt;
  const Vec2 through_water = *ground * direction - sample.velocity;
  NavigationState state{middle, std::atan2(through_water.y(), through_water.x())};

  const double h = (input.to_time - t_middle) / input.steps;
  double t = t_middle;
  const auto advance = [](const NavigationState& s, const NavigationRate& r, double dt) {
    return NavigationState{s.position + dt * r.velocity, s.heading_rad + dt * r.heading_rate};
  };
  for (int step = 0; step < input.steps; ++step) {
    if (step > 0) sample = probe.VelocityAndGradient(state.position, t);
    const NavigationRate k1 = ZermeloRate(state, sample, input.speed);
    const NavigationState s2 = advance(state, k1, 0.5 * h);
    const NavigationRate k2 =
        ZermeloRate(s2, probe.VelocityAndGradient(s2.position, t + 0.5 * h), input.speed);
    const NavigationState s3 = advance(state, k2, 0.5 * h);
    const NavigationRate k3 =
        ZermeloRate(s3, probe.VelocityAndGradient(s3.position, t + 0.5 * h), input.speed);
    const NavigationState s4 = advance(state, k3, h);
    const NavigationRate k4 =
        ZermeloRate(s4, probe.VelocityAndGradient(s4.position, t + h), input.speed);
    state.heading_rad +=
        h / 6.0 *
        (k1.heading_rate + 2.0 * k2.heading_rate + 2.0 * k3.heading_rate + k4.heading_rate);
    state.position += h / 6.0 * (k1.velocity + 2.0 * k2.velocity + 2.0 * k3.velocity + k4.velocity);
    t += h;
  }
  const Vec2 over_ground = input.current_at_to + input.speed * Vec2(std::cos(state.heading_rad),
                                                                    std::sin(state.heading_rad));
  return PredictedCourse{std::atan2(over_ground.y(), over_ground.x()), over_ground};
}

}  // namespace zermelo::core
