#include "core/control/zermelo_shooting.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <exception>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <utility>

#include <boost/math/tools/toms748_solve.hpp>
#include <boost/numeric/odeint/stepper/generation.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>

#include "core/common/format.h"
#include "core/control/zermelo_dynamics.h"

namespace zermelo::core {
namespace {

namespace odeint = boost::numeric::odeint;

using State = std::array<double, 3>;  // x, y, heading
constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kStopPollSteps = 64;

bool Finite(const Vec2& p) {
  return std::isfinite(p.x()) && std::isfinite(p.y());
}
bool Finite(const State& s) {
  return std::isfinite(s[0]) && std::isfinite(s[1]) && std::isfinite(s[2]);
}
Vec2 PositionOf(const State& s) {
  return {s[0], s[1]};
}
double Cross(const Vec2& a, const Vec2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// The right-hand side of the extremal equations. It remembers its last evaluation: Dormand-Prince
// is first-same-as-last, so the last call of an accepted step is at the step's end, and the
// closest-approach test can reuse it instead of sampling the field again.
class ExtremalSystem {
 public:
  ExtremalSystem(const CurrentField& field, double depth_m, double speed)
      : field_(&field), depth_m_(depth_m), speed_(speed) {}

  void operator()(const State& x, State& dxdt, double t) {
    const NavigationState state{PositionOf(x), x[2]};
    const NavigationRate rate =
        ZermeloRate(state, field_->VelocityAndGradient(state.position, depth_m_, t), speed_);
    dxdt = {rate.velocity.x(), rate.velocity.y(), rate.heading_rate};
    last_x_ = x;
    last_t_ = t;
    last_dxdt_ = dxdt;
  }

  State Derivative(const State& x, double t) {
    if (t == last_t_ && x == last_x_) return last_dxdt_;
    State dxdt{};
    (*this)(x, dxdt, t);
    return dxdt;
  }

 private:
  const CurrentField* field_;
  double depth_m_;
  double speed_;
  State last_x_{kInf, kInf, kInf};
  double last_t_ = kInf;
  State last_dxdt_{};
};

using Stepper = odeint::result_of::make_dense_output<odeint::runge_kutta_dopri5<State>>::type;

// One shot's closest approach to the goal.
struct Shot {
  double heading = 0.0;       // initial heading
  double time = 0.0;          // absolute time of the closest approach
  double distance = kInf;     // |position(time) - goal|
  double signed_miss = kInf;  // +distance when the goal lies left of the motion over ground
  Vec2 point = Vec2::Zero();
  double heading_at = 0.0;  // heading at the closest approach
};

struct Interval {
  Shot a;
  Shot b;
  int depth = 0;
};

class Shooter {
 public:
  Shooter(const CurrentField& field, Vec2 start, Vec2 goal, double depart_time,
          const ShootingOptions& options, const StopCondition& stop)
      : field_(field),
        start_(std::move(start)),
        goal_(std::move(goal)),
        t0_(depart_time),
        options_(options),
        stop_(stop) {
    t_end_ = std::min(t0_ + options_.max_time, field_.Span().end);
    span_end_ = field_.Span().end;
    const Box domain = field_.Domain();
    const Vec2 size = domain.max - domain.min;
    if (Finite(size) && size.x() > 0.0 && size.y() > 0.0) {
      // Far enough out that a trajectory there has left the currents that could bring it back.
      const double margin = 0.5 * size.maxCoeff();
      exit_box_ = Box{domain.min - Vec2(margin, margin), domain.max + Vec2(margin, margin)};
      const double bound = field_.SpeedBound(*exit_box_, {t0_, t_end_});
      if (std::isfinite(bound) && bound >= 0.0) reach_ = options_.speed + bound;
    }
  }

  // Closest approaches are taken over [t0, t0 + horizon] (never past max_time or the field's span).
  void set_horizon(double horizon) {
    t_end_ = std::min(t0_ + std::min(horizon, options_.max_time), span_end_);
  }
  // An upper bound on the speed over ground (infinite when the field has no finite domain).
  double reach() const { return reach_; }
  bool stopped() const { return stopped_; }
  std::int64_t shots() const { return shots_; }

  // Integrates the extremal that leaves with `heading` and returns its closest approach to the
  // goal over [t0, t_end] (or until it leaves the exit box, or provably cannot come closer).
  // `record`, if given, receives every accepted step. Returns nothing once `stop` fired.
  std::optional<Shot> Fly(double heading, double tolerance,
                          std::vector<TrajectoryPoint>* record = nullptr) {
    if (stopped_) return std::nullopt;
    ++shots_;
    ExtremalSystem system(field_, options_.depth_m, options_.speed);
    Stepper stepper =
        odeint::make_dense_output(tolerance, tolerance, odeint::runge_kutta_dopri5<State>());
    State x{start_.x(), start_.y(), heading};
    stepper.initialize(x, t0_, 1e-3 * (t_end_ - t0_));

    Shot best;
    best.heading = heading;
    best.heading_at = heading;
    Consider(best, t0_, x, system.Derivative(x, t0_));
    if (record != nullptr) record->push_back({t0_, start_, heading});

    double f_prev = ApproachRate(x, system.Derivative(x, t0_));
    double d_prev = (start_ - goal_).norm();
    double t_last = t0_;
    State x_last = x;
    State dx_last = system.Derivative(x, t0_);
    int steps = 0;
    while (stepper.current_time() < t_end_) {
      if (++steps % kStopPollSteps == 0 && stop_.ShouldStop()) {
        stopped_ = true;
        return std::nullopt;
      }
      stepper.do_step(std::ref(system));
      const double t_a = stepper.previous_time();
      double t_b = stepper.current_time();
      State x_b = stepper.current_state();
      if (t_b > t_end_) {
        t_b = t_end_;
        stepper.calc_state(t_b, x_b);
      }
      if (!Finite(x_b)) break;
      const State dx_b = system.Derivative(x_b, t_b);
      const double f_b = ApproachRate(x_b, dx_b);
      const double d_b = (PositionOf(x_b) - goal_).norm();
      // d^2 has a local minimum inside the step where (x - goal) . dx/dt turns from - to +. The
      // controlled steps are short against the path's radius of curvature, so a step never holds
      // both a minimum and a maximum of the distance.
      if (f_prev < 0.0 && f_b >= 0.0 && !(LowerBound(d_prev, d_b, t_b - t_a) > best.distance)) {
        SolveMinimum(stepper, system, t_a, t_b, f_prev, f_b, best);
      }
      if (record != nullptr) record->push_back({t_b, PositionOf(x_b), x_b[2]});
      f_prev = f_b;
      d_prev = d_b;
      t_last = t_b;
      x_last = x_b;
      dx_last = dx_b;
      if (exit_box_ && !exit_box_->Contains(PositionOf(x_b))) break;
      if (d_b - reach_ * (t_end_ - t_b) > best.distance) break;  // it cannot come closer any more
    }
    // A minimum at the end of the integrated span (still approaching when it stopped).
    Consider(best, t_last, x_last, dx_last);
    return best;
  }

 private:
  double ApproachRate(const State& x, const State& dxdt) const {
    return (x[0] - goal_.x()) * dxdt[0] + (x[1] - goal_.y()) * dxdt[1];
  }

  // No point of a step of duration dt can be nearer the goal than this.
  double LowerBound(double d_a, double d_b, double dt) const {
    return 0.5 * (d_a + d_b - reach_ * dt);
  }

  void Consider(Shot& best, double t, const State& x, const State& dxdt) const {
    const Vec2 p = PositionOf(x);
    const double d = (p - goal_).norm();
    if (!(d < best.distance)) return;
    best.time = t;
    best.distance = d;
    best.point = p;
    best.heading_at = x[2];
    const double side = Cross(Vec2(dxdt[0], dxdt[1]), goal_ - p);
    best.signed_miss = side >= 0.0 ? d : -d;
  }

  void SolveMinimum(const Stepper& stepper, ExtremalSystem& system, double t_a, double t_b,
                    double f_a, double f_b, Shot& best) const {
    State x{};
    const auto rate = [&](double t) {
      stepper.calc_state(t, x);
      return ApproachRate(x, system.Derivative(x, t));
    };
    double t_min = t_b;
    if (f_b > 0.0) {
      std::uintmax_t iterations = 64;
      const auto [lo, hi] = boost::math::tools::toms748_solve(
          rate, t_a, t_b, f_a, f_b, boost::math::tools::eps_tolerance<double>(), iterations);
      t_min = 0.5 * (lo + hi);
    }
    stepper.calc_state(t_min, x);
    Consider(best, t_min, x, system.Derivative(x, t_min));
  }

  const CurrentField& field_;
  Vec2 start_;
  Vec2 goal_;
  double t0_;
  double t_end_;
  double span_end_;
  const ShootingOptions& options_;
  const StopCondition& stop_;
  std::optional<Box> exit_box_;
  double reach_ = kInf;  // speed bound over ground inside the exit box (infinite: no pruning)
  bool stopped_ = false;
  std::int64_t shots_ = 0;
};

bool SignChange(const Shot& a, const Shot& b) {
  return std::signbit(a.signed_miss) != std::signbit(b.signed_miss);
}

double NormalizeHeading(double heading) {
  return std::remainder(heading, kTwoPi);
}

Status StopStatus(const StopCondition& stop) {
  if (stop.Cancelled()) return {StatusCode::kCancelled, "SolveZermelo cancelled"};
  return {StatusCode::kDeadlineExceeded, "SolveZermelo deadline exceeded"};
}

std::string Got(double value) {
  return " (got " + FormatNumber(value) + ")";
}

// The scan and the refinement: sorted shots over one turn and the intervals between them whose
// signed miss changes sign, once refinement is done with them.
struct Exploration {
  std::vector<Interval> brackets;
  bool complete = true;
};

std::optional<Exploration> Explore(Shooter& shooter, const Vec2& start, const Vec2& goal,
                                   const ShootingOptions& options) {
  const double coarse = std::max(options.exploration_tolerance, options.integration_tolerance);
  const double split_distance = options.split_distance_fraction * (goal - start).norm();
  // 1. The uniform scan, starting on the direct heading to the goal.
  const Vec2 direct = goal - start;
  const double base = std::atan2(direct.y(), direct.x());
  const int n = options.initial_headings;
  std::vector<Shot> scan;
  scan.reserve(static_cast<std::size_t>(n) + 1);
  for (int i = 0; i < n; ++i) {
    const std::optional<Shot> shot = shooter.Fly(base + kTwoPi * i / n, coarse);
    if (!shot) return std::nullopt;
    scan.push_back(*shot);
  }
  Shot wrap = scan.front();  // the same trajectory, one turn on
  wrap.heading += kTwoPi;
  scan.push_back(wrap);

  // 2. Adaptive refinement, breadth first so that a budget cut leaves the coarse levels done.
  Exploration result;
  std::deque<Interval> queue;
  for (std::size_t i = 0; i + 1 < scan.size(); ++i) queue.push_back({scan[i], scan[i + 1], 0});
  while (!queue.empty()) {
    const Interval interval = queue.front();
    queue.pop_front();
    const Shot& a = interval.a;
    const Shot& b = interval.b;
    const bool sign_change = SignChange(a, b);
    const double spread = (a.point - b.point).norm();
    const bool jump = spread > split_distance;
    // The ends pass near the goal and move by more than the nearer miss: two roots may hide here.
    const bool fold = !sign_change && spread > std::min(a.distance, b.distance);
    const double width = b.heading - a.heading;
    const bool splittable =
        interval.depth < options.max_refinement_depth && width > options.min_heading_interval_rad;
    if ((jump || fold) && splittable) {
      if (shooter.shots() >= options.max_trajectories) {
        result.complete = false;
      } else {
        const std::optional<Shot> mid = shooter.Fly(0.5 * (a.heading + b.heading), coarse);
        if (!mid) return std::nullopt;
        queue.push_back({a, *mid, interval.depth + 1});
        queue.push_back({*mid, b, interval.depth + 1});
        continue;
      }
    }
    // A sign change across a jump that survived refinement to the narrowest interval is a
    // discontinuity: no heading representable there could bring the miss down to the tolerance.
    if (sign_change && !(jump && width <= options.min_heading_interval_rad)) {
      result.brackets.push_back(interval);
    }
  }
  return result;
}

// Solves one bracket of the exploration at the full integration tolerance. Returns the nearest
// shot found, a hit if its distance is within the goal tolerance; nothing once `stop` fired.
std::optional<Shot> SolveBracket(Shooter& shooter, const Interval& bracket,
                                 const ShootingOptions& options) {
  const double fine = options.integration_tolerance;
  const double tolerance = options.goal_tolerance;
  Shot a = bracket.a;
  Shot b = bracket.b;
  if (options.exploration_tolerance > fine) {  // explored more loosely: re-fly the ends
    const std::optional<Shot> fine_a = shooter.Fly(a.heading, fine);
    const std::optional<Shot> fine_b = shooter.Fly(b.heading, fine);
    if (!fine_a || !fine_b) return std::nullopt;
    a = *fine_a;
    b = *fine_b;
    if (!SignChange(a, b) && std::min(a.distance, b.distance) > tolerance) {
      // The looser exploration put the root just beyond an end: look past the nearer one.
      const bool past_a = a.distance < b.distance;
      const double width = b.heading - a.heading;
      bool found = false;
      for (int k = 0; k < 4 && !found; ++k) {
        const double offset = width * std::ldexp(1.0, k);
        const std::optional<Shot> probe =
            shooter.Fly(past_a ? a.heading - offset : b.heading + offset, fine);
        if (!probe) return std::nullopt;
        if (past_a && SignChange(*probe, a)) {
          b = a;
          a = *probe;
          found = true;
        } else if (!past_a && SignChange(b, *probe)) {
          a = b;
          b = *probe;
          found = true;
        }
      }
      if (!found) return a.distance < b.distance ? a : b;
    }
  }
  Shot nearest = a.distance < b.distance ? a : b;
  if (nearest.distance <= tolerance) return nearest;
  const auto miss = [&](double heading) {
    const std::optional<Shot> shot = shooter.Fly(heading, fine);
    if (!shot) return 0.0;  // ends the solve; the caller reports the stop
    if (shot->distance < nearest.distance) nearest = *shot;
    return shot->signed_miss;
  };
  // Stop once the miss is well inside the tolerance, or the bracket is down to rounding, or the
  // miss stays large while the bracket shrinks a millionfold below the bracket's mean slope: a
  // jump (the closest approach changing loops), which would otherwise cost a full bisection.
  const double mean_slope = std::abs(a.signed_miss - b.signed_miss) / (b.heading - a.heading);
  const auto done = [&](double lo, double hi) {
    return nearest.distance <= 1e-2 * tolerance ||
           hi - lo <= 4.0 * std::numeric_limits<double>::epsilon() * std::abs(hi) ||
           nearest.distance > 1e6 * mean_slope * (hi - lo);
  };
  std::uintmax_t iterations = 200;
  boost::math::tools::toms748_solve(miss, a.heading, b.heading, a.signed_miss, b.signed_miss, done,
                                    iterations);
  if (shooter.stopped()) return std::nullopt;
  return nearest;
}

Result<OptimalTrajectory> Solve(const CurrentField& field, const Vec2& start, const Vec2& goal,
                                double depart_time, const ShootingOptions& options,
                                const StopCondition& stop) {
  if (start == goal) {
    OptimalTrajectory trivial;
    trivial.points.push_back({depart_time, start, 0.0});
    trivial.extremals_found = 1;
    return trivial;
  }
  Shooter shooter(field, start, goal, depart_time, options, stop);
  // Iterative deepening of the horizon: the closest-approach map grows ever more intricate with
  // the horizon (loops, jumps), and so does the refinement's work, but every extremal that
  // arrives within a horizon is a root of that horizon's miss. So start from twice the lower
  // bound on the travel time and double until some heading hits.
  const double lower_bound = (goal - start).norm() / shooter.reach();
  double horizon = std::isfinite(shooter.reach()) ? 2.0 * lower_bound : options.max_time;
  std::vector<Shot> hits;
  bool complete = true;
  for (;;) {
    horizon = std::min(horizon, options.max_time);
    shooter.set_horizon(horizon);
    const std::optional<Exploration> exploration = Explore(shooter, start, goal, options);
    if (!exploration) return StopStatus(stop);
    complete = exploration->complete;
    // 3. Solve each bracketed sign change; keep it only if the miss really vanishes.
    for (const Interval& bracket : exploration->brackets) {
      // Both ends nearest at the departure: the sign flips where the first motion points
      // straight away from the goal, which is no root.
      if (bracket.a.time == depart_time && bracket.b.time == depart_time) continue;
      const std::optional<Shot> nearest = SolveBracket(shooter, bracket, options);
      if (!nearest) return StopStatus(stop);
      if (nearest->distance <= options.goal_tolerance) hits.push_back(*nearest);
    }
    if (!hits.empty() || horizon >= options.max_time) break;
    horizon *= 2.0;
  }
  if (hits.empty()) {
    return NotFound("no heading reaches the goal within max_time " +
                    FormatNumber(options.max_time));
  }

  // Distinct extremals: hits whose headings differ by more than rounding in the solve.
  std::sort(hits.begin(), hits.end(), [](const Shot& x, const Shot& y) {
    return NormalizeHeading(x.heading) < NormalizeHeading(y.heading);
  });
  int distinct = 0;
  for (std::size_t i = 0; i < hits.size(); ++i) {
    if (i == 0 ||
        NormalizeHeading(hits[i].heading) - NormalizeHeading(hits[i - 1].heading) > 1e-9) {
      ++distinct;
    }
  }
  if (distinct > 1 &&
      NormalizeHeading(hits.front().heading) + kTwoPi - NormalizeHeading(hits.back().heading) <=
          1e-9) {
    --distinct;  // the same extremal on both sides of +-pi
  }
  const Shot fastest = *std::min_element(
      hits.begin(), hits.end(), [](const Shot& x, const Shot& y) { return x.time < y.time; });

  OptimalTrajectory result;
  result.travel_time = fastest.time - depart_time;
  result.initial_heading_rad = NormalizeHeading(fastest.heading);
  result.miss_distance = fastest.distance;
  result.extremals_found = distinct;
  result.refinement_complete = complete;
  std::vector<TrajectoryPoint> flown;
  if (!shooter.Fly(fastest.heading, options.integration_tolerance, &flown)) {
    return StopStatus(stop);
  }
  for (const TrajectoryPoint& point : flown) {
    if (point.t >= fastest.time) break;
    result.points.push_back(point);
  }
  result.points.push_back({fastest.time, fastest.point, fastest.heading_at});
  result.trajectories_flown = shooter.shots();
  return result;
}

}  // namespace

Status ShootingOptions::Validate() const {
  if (!(speed > 0.0) || !std::isfinite(speed)) {
    return InvalidArgument("speed must be a positive number" + Got(speed));
  }
  if (!(max_time > 0.0) || !std::isfinite(max_time)) {
    return InvalidArgument("max_time must be a positive number" + Got(max_time));
  }
  if (!(depth_m >= 0.0) || !std::isfinite(depth_m)) {
    return InvalidArgument("depth_m must be a non-negative number" + Got(depth_m));
  }
  if (initial_headings < 4 || initial_headings > (1 << 20)) {
    return InvalidArgument("initial_headings must be in [4, 2^20] (got " +
                           std::to_string(initial_headings) + ")");
  }
  if (!(goal_tolerance > 0.0) || !std::isfinite(goal_tolerance)) {
    return InvalidArgument("goal_tolerance must be a positive number" + Got(goal_tolerance));
  }
  // Below ~1e-15 the step controller cannot meet the tolerance in double precision.
  if (!(integration_tolerance >= 1e-15) || !(integration_tolerance <= 1e-2)) {
    return InvalidArgument("integration_tolerance must be in [1e-15, 1e-2]" +
                           Got(integration_tolerance));
  }
  if (!(exploration_tolerance >= 1e-15) || !(exploration_tolerance <= 1e-2)) {
    return InvalidArgument("exploration_tolerance must be in [1e-15, 1e-2]" +
                           Got(exploration_tolerance));
  }
  if (!(split_distance_fraction > 0.0) || !std::isfinite(split_distance_fraction)) {
    return InvalidArgument("split_distance_fraction must be a positive number" +
                           Got(split_distance_fraction));
  }
  if (!(min_heading_interval_rad > 0.0) || !(min_heading_interval_rad < 1.0)) {
    return InvalidArgument("min_heading_interval_rad must be in (0, 1)" +
                           Got(min_heading_interval_rad));
  }
  if (max_refinement_depth < 0 || max_refinement_depth > 64) {
    return InvalidArgument("max_refinement_depth must be in [0, 64] (got " +
                           std::to_string(max_refinement_depth) + ")");
  }
  if (max_trajectories < initial_headings) {
    return InvalidArgument("max_trajectories must be at least initial_headings (got " +
                           std::to_string(max_trajectories) + ")");
  }
  return OkStatus();
}

Result<OptimalTrajectory> SolveZermelo(const CurrentField& field, const Vec2& start,
                                       const Vec2& goal, double depart_time,
                                       const ShootingOptions& options, const StopCondition& stop) {
  if (Status status = options.Validate(); !status.ok()) return status;
  if (!Finite(start)) return InvalidArgument("start must be finite");
  if (!Finite(goal)) return InvalidArgument("goal must be finite");
  if (!std::isfinite(depart_time)) return InvalidArgument("depart_time must be finite");
  const Box domain = field.Domain();
  if (domain.max.x() > domain.min.x() && domain.max.y() > domain.min.y()) {
    if (!domain.Contains(start)) return OutOfRange("start lies outside the field's domain");
    if (!domain.Contains(goal)) return OutOfRange("goal lies outside the field's domain");
  }
  const TimeWindow span = field.Span();
  if (!(depart_time >= span.begin && depart_time < span.end)) {
    return OutOfRange("depart_time lies outside the field's time span" + Got(depart_time));
  }
  if (stop.ShouldStop()) return StopStatus(stop);
  try {
    return Solve(field, start, goal, depart_time, options, stop);
  } catch (const std::exception& e) {
    // Odeint throws when the step size collapses; Boost.Math on a broken bracket. Both are bugs
    // or a field that is not smooth enough to integrate.
    return Internal(std::string("SolveZermelo: ") + e.what());
  }
}

}  // namespace zermelo::core
