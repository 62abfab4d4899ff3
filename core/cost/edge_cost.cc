#include "core/cost/edge_cost.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "core/common/format.h"

namespace zermelo::core {

Status EdgeCostOptions::Validate() const {
  if (!(speed > 0.0) || !std::isfinite(speed)) {
    return InvalidArgument("speed must be a positive number (got " + FormatNumber(speed) + ")");
  }
  if (!(relative_tolerance >= kMinRelativeTolerance) || !(relative_tolerance < 1e-1)) {
    return InvalidArgument("edge relative_tolerance must be in [" +
                           FormatNumber(kMinRelativeTolerance) + ", 0.1) (got " +
                           FormatNumber(relative_tolerance) + ")");
  }
  if (max_halvings < 1 || max_halvings > 60) {
    return InvalidArgument("edge max_halvings must be in [1, 60]");
  }
  return OkStatus();
}

std::optional<double> GroundSpeed(const Vec2& direction, const Vec2& w, double speed) {
  const double along = direction.dot(w);
  const double disc = along * along + speed * speed - w.squaredNorm();
  if (disc < 0.0) return std::nullopt;
  const double ground = along + std::sqrt(disc);
  if (!(ground > 0.0)) return std::nullopt;
  return ground;
}

namespace {

// The rounding an error estimate carries, in units of epsilon times |t|: t is rounded in each of
// the three RK4 steps it is compared through.
constexpr double kRoundingUlps = 16.0;

// dt/ds along one edge: the time the vehicle needs per unit distance at (s, t). A point where the
// vehicle cannot hold the line marks the whole edge infeasible.
class Pace {
 public:
  Pace(FieldProbe& probe, Vec2 a, Vec2 e, double speed)
      : probe_(probe), a_(std::move(a)), e_(std::move(e)), speed_(speed) {}

  double At(double s, double t) { return FromCurrent(probe_.Velocity(a_ + s * e_, t)); }
  double FromCurrent(const Vec2& w) {
    const std::optional<double> ground = GroundSpeed(e_, w, speed_);
    if (!ground) {
      infeasible_ = true;
      return 0.0;
    }
    return 1.0 / *ground;
  }
  bool infeasible() const { return infeasible_; }

  // One classic RK4 step of dt/ds from (s, t) over h, given the pace at the start.
  double Step(double s, double t, double h, double pace_start) {
    const double k2 = At(s + 0.5 * h, t + 0.5 * h * pace_start);
    const double k3 = At(s + 0.5 * h, t + 0.5 * h * k2);
    const double k4 = At(s + h, t + h * k3);
    return t + h / 6.0 * (pace_start + 2.0 * k2 + 2.0 * k3 + k4);
  }

 private:
  FieldProbe& probe_;
  Vec2 a_;
  Vec2 e_;
  double speed_;
  bool infeasible_ = false;
};

}  // namespace

std::optional<double> EdgeCost::TravelTime(const Vec2& a, const Vec2& b, double t0,
                                           double max_time) {
  return TravelTime(a, b, t0, probe_->Velocity(a, t0), max_time);
}

std::optional<double> EdgeCost::TravelTime(const Vec2& a, const Vec2& b, double t0,
                                           const Vec2& current_at_a, double max_time) {
  ++calls_;
  const Vec2 delta = b - a;
  const double length = delta.norm();
  if (length == 0.0) return 0.0;
  Pace pace(*probe_, a, delta / length, options_.speed);
  const double tol = options_.relative_tolerance;
  const double min_step = length * std::ldexp(1.0, -options_.max_halvings);

  double done = 0.0;  // distance covered
  double t = t0;
  double pace_start = pace.FromCurrent(current_at_a);
  double h = length;
  while (!pace.infeasible()) {
    h = std::min(h, length - done);
    // One step over h against two over h / 2.
    const double t_full = pace.Step(done, t, h, pace_start);
    const double t_half = pace.Step(done, t, 0.5 * h, pace_start);
    const double t_halves =
        pace.Step(done + 0.5 * h, t_half, 0.5 * h, pace.At(done + 0.5 * h, t_half));
    if (pace.infeasible()) break;
    const double error = std::abs(t_halves - t_full);
    const double segment_time = t_halves - t;
    // Far from time 0 (Unix seconds are 1.7e9) a double resolves only ~ulp(t): an error within
    // the rounding of t is met, else the step halves to min_step on every segment.
    const double allowed = std::max(
        tol * segment_time, kRoundingUlps * std::numeric_limits<double>::epsilon() * std::abs(t));
    if (error <= allowed || h <= min_step) {
      t = t_halves + (t_halves - t_full) / 15.0;  // Richardson: both are fourth order
      done += h;
      if (t - t0 > max_time) return std::nullopt;
      if (done >= length) return t - t0;
      pace_start = pace.At(done, t);
      // Local error ~ h^5: grow toward the step that would just meet the tolerance.
      const double ratio = error > 0.0 ? allowed / error : 32.0;
      h = std::max(min_step, h * std::clamp(0.9 * std::pow(ratio, 0.2), 0.5, 4.0));
    } else {
      h = std::max(min_step, 0.5 * h);
    }
  }
  return std::nullopt;
}

}  // namespace zermelo::core
