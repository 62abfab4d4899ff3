#include "tests/bench/refly.h"

#include <array>
#include <cmath>
#include <limits>

#include <boost/numeric/odeint/integrate/integrate_adaptive.hpp>
#include <boost/numeric/odeint/stepper/generation.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>

namespace zermelo::bench {
namespace {

using State = std::array<double, 1>;  // the time at distance s along the leg

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The time to fly a -> b from t0, or NaN when the vehicle cannot hold the line somewhere.
double FlyLeg(const core::CurrentField& field, const core::Vec2& a, const core::Vec2& b, double t0,
              double speed, double tolerance) {
  const core::Vec2 delta = b - a;
  const double length = delta.norm();
  if (length == 0.0) return 0.0;
  const core::Vec2 e = delta / length;
  bool infeasible = false;
  const auto pace = [&](const State& x, State& dxds, double s) {
    const core::Vec2 w = field.Velocity(a + s * e, 0.0, x[0]);
    const double along = e.dot(w);
    const double disc = along * along + speed * speed - w.squaredNorm();
    const double ground = disc >= 0.0 ? along + std::sqrt(disc) : 0.0;
    if (!(ground > 0.0)) infeasible = true;
    dxds[0] = ground > 0.0 ? 1.0 / ground : 0.0;
  };
  namespace odeint = boost::numeric::odeint;
  auto stepper = odeint::make_controlled(tolerance, tolerance, odeint::runge_kutta_dopri5<State>());
  State state{t0};
  odeint::integrate_adaptive(stepper, pace, state, 0.0, length, length / 64.0);
  return infeasible ? kNaN : state[0] - t0;
}

}  // namespace

double ReflyArrivalTime(const core::CurrentField& field, const std::vector<core::PathPoint>& path,
                        double speed, double tolerance) {
  if (path.size() < 2) return kNaN;
  return ReflyArrivalTimes(field, path, speed, tolerance).back();
}

std::vector<double> ReflyArrivalTimes(const core::CurrentField& field,
                                      const std::vector<core::PathPoint>& path, double speed,
                                      double tolerance) {
  std::vector<double> times;
  if (path.empty()) return times;
  times.reserve(path.size());
  times.push_back(path.front().time);
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const double t = times.back();
    times.push_back(t + FlyLeg(field, path[i].position, path[i + 1].position, t, speed, tolerance));
  }
  return times;
}

}  // namespace zermelo::bench
