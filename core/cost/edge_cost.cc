#include "core/cost/edge_cost.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <boost/numeric/odeint/algebra/vector_space_algebra.hpp>
#include <boost/numeric/odeint/stepper/controlled_runge_kutta.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>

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
namespace odeint = boost::numeric::odeint;

// Trial steps that correct the aim at a time break.
constexpr int kAimPasses = 2;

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

  // One step of Butcher's six-stage fifth-order method (J. C. Butcher 1964; as in Chapra and
  // Canale, "Numerical Methods for Engineers", 25.3.4) from (s, t) over h, given the pace at the
  // start: the time at s + h, and its difference from Simpson's rule on the stages at 0, h/2 and
  // h. As a quadrature (a pace that does not depend on t) the step is Boole's rule and the
  // difference is 16/15 of the one step doubling measures (Simpson over h against Simpson over
  // its halves): the same estimate in five current model calls instead of ten. England's 4(5)
  // pair, with Simpson as a true fourth-order member, weighs its stage at the step's end (whose
  // predicted time can overshoot a time break) more in its value than in its estimate and misses
  // that kink (2e-5 on tests/core/edge_cost_breaks_test.cc); here it weighs -8/90 in the
  // estimate against 7/90 in the value.
  struct Embedded {
    double time;
    double error;
  };
  Embedded Butcher(double s, double t, double h, double k1) {
    const double k2 = At(s + 0.25 * h, t + 0.25 * h * k1);
    const double k3 = At(s + 0.25 * h, t + 0.125 * h * (k1 + k2));
    const double k4 = At(s + 0.5 * h, t + h * (k3 - 0.5 * k2));
    const double k5 = At(s + 0.75 * h, t + h / 16.0 * (3.0 * k1 + 9.0 * k4));
    const double k6 =
        At(s + h, t + h / 7.0 * (-3.0 * k1 + 2.0 * k2 + 12.0 * k3 - 12.0 * k4 + 8.0 * k5));
    return {.time = t + h / 90.0 * (7.0 * k1 + 32.0 * k3 + 12.0 * k4 + 32.0 * k5 + 7.0 * k6),
            .error = h / 90.0 * (-8.0 * k1 + 32.0 * k3 - 48.0 * k4 + 32.0 * k5 - 8.0 * k6)};
  }

 private:
  FieldProbe& probe_;
  Vec2 a_;
  Vec2 e_;
  double speed_;
  bool infeasible_ = false;
};

// Where the field is not smooth along the edge: its time breaks (where the vehicle's clock passes
// them) and its space breaks (distances along the edge). Steps end on them, so that no Runge-Kutta
// step straddles a kink.
class Breaks {
 public:
  Breaks(std::span<const double> times, const std::vector<double>& fractions, double length,
         double t0)
      : times_(times),
        next_time_(std::upper_bound(times_.begin(), times_.end(), t0)),
        fractions_(fractions),
        length_(length) {}

  struct Step {
    double size = 0.0;
    bool ends_on_time_break = false;
    bool ends_on_space_break = false;
    bool ends_on_break() const { return ends_on_time_break || ends_on_space_break; }
  };

  // The step from (done, t) the control's h allows, cut short to end on the next break. A time
  // break is aimed at from the pace at the step's start and corrected with the mean pace of trial
  // steps: one missed by a few metres would leave a kink just inside the next step. The trials
  // are RK4 steps (three current model calls each) or, with `midpoint`, the pace at the trial's
  // midpoint (one call): that misses by more, but on RTOFS the retries cost less than the calls
  // it saves (zermelo-edge-bench).
  std::span<const double> times() const { return times_; }

  Step Limit(Pace& pace, double done, double t, double pace_start, double h, double min_step,
             bool midpoint) {
    Step step{.size = h};
    if (next_space_ < fractions_.size()) {
      const double to_break = fractions_[next_space_] * length_ - done;
      if (to_break < step.size) {
        step.size = std::max(to_break, min_step);
        step.ends_on_space_break = true;
      }
    }
    if (next_time_ != times_.end()) {
      const double to_break = (*next_time_ - t) / pace_start;
      if (to_break < step.size) {
        step.size = std::max(to_break, min_step);
        for (int pass = 0; pass < kAimPasses && step.size > min_step; ++pass) {
          const double mean_pace =
              midpoint ? pace.At(done + 0.5 * step.size, t + 0.5 * step.size * pace_start)
                       : (pace.Step(done, t, step.size, pace_start) - t) / step.size;
          if (!(mean_pace > 0.0)) break;
          step.size = std::clamp((*next_time_ - t) / mean_pace, min_step, h);
        }
        step.ends_on_time_break = true;
        step.ends_on_space_break = false;
      }
    }
    return step;
  }

  // After an accepted step that ended at (done, t). A time break aimed at counts as passed even
  // if the step ended a hair short of it.
  void Passed(const Step& step, double done, double t) {
    if (step.ends_on_time_break) ++next_time_;
    next_time_ = std::upper_bound(next_time_, times_.end(), t);
    if (step.ends_on_space_break) ++next_space_;
    while (next_space_ < fractions_.size() && fractions_[next_space_] * length_ <= done) {
      ++next_space_;
    }
  }

 private:
  std::span<const double> times_;
  std::span<const double>::iterator next_time_;
  const std::vector<double>& fractions_;
  std::size_t next_space_ = 0;
  double length_;
};

// Where the vehicle barely makes way (an opposing current nearly as fast as V), the pace dt/ds
// has a pole: each Runge-Kutta step in distance must shrink, and the integration creeps at the
// smallest steps while the clock runs. In time the same motion is smooth (ds/dt is the ground
// speed, small and slowly varying), so there the edge is integrated in time instead, with
// Dormand-Prince 5(4) and its dense output, until the vehicle makes way again, arrives, or is
// late. The error is held to the same relative_tolerance of each step's time.
class Creep {
 public:
  enum class Outcome { kMakesWay, kArrived, kLate, kInfeasible };

  Creep(FieldProbe& probe, Vec2 a, Vec2 e, double length, double speed, double tolerance, double t0,
        std::span<const double> time_breaks)
      : probe_(probe),
        a_(std::move(a)),
        e_(std::move(e)),
        length_(length),
        speed_(speed),
        t0_(t0),
        time_breaks_(time_breaks),
        stepper_(ErrorChecker(length * std::numeric_limits<double>::epsilon(),
                              kToleranceFactor * tolerance, 0.0, 1.0)) {}

  // Integrates from `done` and `elapsed` (updated), where the ground speed is `ground`, while it
  // stays below kResumeFraction * V. `dt` is the first time step to try.
  Outcome Run(double& done, double& elapsed, double ground, double dt, double max_time) {
    auto next_break = std::upper_bound(time_breaks_.begin(), time_breaks_.end(), t0_ + elapsed);
    const auto system = [this](const double& d, double& g, double tau) { System(d, g, tau); };
    for (int attempt = 0; attempt < kMaxAttempts; ++attempt) {
      double step = dt;
      const bool to_break = next_break != time_breaks_.end() && t0_ + elapsed + step > *next_break;
      if (to_break) step = *next_break - (t0_ + elapsed);
      const double done_before = done;
      const double ground_before = ground;
      const double elapsed_before = elapsed;
      if (stepper_.try_step(system, done, ground, elapsed, step) != odeint::success) {
        if (infeasible_) return Outcome::kInfeasible;
        dt = step;  // the control's smaller step
        continue;
      }
      if (infeasible_) return Outcome::kInfeasible;
      if (done >= length_) {
        elapsed = ArrivalWithin(done_before, ground_before, elapsed_before, done, ground, elapsed);
        done = length_;
        return elapsed > max_time ? Outcome::kLate : Outcome::kArrived;
      }
      if (elapsed > max_time) return Outcome::kLate;
      if (ground > kResumeFraction * speed_) return Outcome::kMakesWay;
      if (to_break) ++next_break;
      next_break = std::upper_bound(next_break, time_breaks_.end(), t0_ + elapsed);
      dt = to_break ? std::max(dt, step) : step;
    }
    return Outcome::kLate;  // creeping for kMaxAttempts steps: no use to any search
  }

  // Below this fraction of V the distance integration hands over to Run().
  static constexpr double kCreepFraction = 0.5;
  // Run() hands back above this one (hysteresis, so the two do not alternate step by step).
  static constexpr double kResumeFraction = 0.7;

 private:
  using Stepper =
      odeint::runge_kutta_dopri5<double, double, double, double, odeint::vector_space_algebra>;
  using ErrorChecker = odeint::default_error_checker<double, odeint::vector_space_algebra,
                                                     odeint::default_operations>;
  static constexpr int kMaxAttempts = 10000;
  // Dormand-Prince's embedded estimate is less conservative than the step doubling with
  // Richardson extrapolation in distance: a tenth of the tolerance gives the same accuracy (jet
  // edges against a 1e-13 integration, tests/core/edge_cost_test.cc), at 2 % more CMC on RTOFS.
  static constexpr double kToleranceFactor = 0.1;

  // Ground speed at distance d and elapsed time tau. Stages of the step that arrives sample past
  // the end of the edge: they see the end's current, which only shapes the dense output there.
  void System(const double& d, double& ground, double tau) {
    const std::optional<double> g =
        GroundSpeed(e_, probe_.Velocity(a_ + std::clamp(d, 0.0, length_) * e_, t0_ + tau), speed_);
    if (!g) infeasible_ = true;
    ground = g.value_or(0.0);
  }

  // The time at which the last step's dense output reaches the end of the edge (bisection: the
  // distance grows monotonically, and the interpolant costs no current model calls).
  double ArrivalWithin(double d0, double g0, double tau0, double d1, double g1, double tau1) {
    double lo = tau0;
    double hi = tau1;
    for (int i = 0; i < 200 && lo < hi; ++i) {
      const double mid = 0.5 * (lo + hi);
      if (mid <= lo || mid >= hi) break;
      double d = 0.0;
      stepper_.stepper().calc_state(mid, d, d0, g0, tau0, d1, g1, tau1);
      (d < length_ ? lo : hi) = mid;
    }
    return hi;
  }

  FieldProbe& probe_;
  Vec2 a_;
  Vec2 e_;
  double length_;
  double speed_;
  double t0_;
  std::span<const double> time_breaks_;
  odeint::controlled_runge_kutta<Stepper, ErrorChecker> stepper_;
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
  if (options_.split_at_space_breaks) {
    probe_->SpaceBreaks(a, b, space_breaks_);
  } else {
    space_breaks_.clear();
  }
  Breaks breaks(options_.aim_at_time_breaks ? probe_->TimeBreaks() : std::span<const double>{},
                space_breaks_, length, t0);

  double done = 0.0;  // distance covered
  double t = t0;
  double pace_start = pace.FromCurrent(current_at_a);
  double h = length;
  double retry_size = 0.0;  // a step from (done, t) already taken, and where it ended
  double retry_time = 0.0;
  while (!pace.infeasible()) {
    if (options_.creep_in_time && pace_start * options_.speed > 1.0 / Creep::kCreepFraction) {
      double elapsed = t - t0;
      Creep creep(*probe_, a, delta / length, length, options_.speed, tol, t0, breaks.times());
      switch (creep.Run(done, elapsed, 1.0 / pace_start, h * pace_start, max_time)) {
        case Creep::Outcome::kArrived:
          return elapsed;
        case Creep::Outcome::kLate:
        case Creep::Outcome::kInfeasible:
          return std::nullopt;
        case Creep::Outcome::kMakesWay:
          break;
      }
      t = t0 + elapsed;
      pace_start = pace.At(done, t);
      breaks.Passed({}, done, t);
      retry_size = 0.0;
      continue;
    }
    h = std::min(h, length - done);
    const Breaks::Step step =
        breaks.Limit(pace, done, t, pace_start, h, min_step, options_.embedded_pair);
    // The first step of an edge is tried knowing nothing of the edge: step doubling's value comes
    // from the halves, so it holds where one step of the pair would be too coarse (jet edges
    // taken whole: 5.7e-5). Later steps are sized from a measured error and take the pair.
    const bool pair = options_.embedded_pair && done > 0.0;
    double t_next = 0.0;  // the time at done + step.size, if accepted
    double error = 0.0;
    double segment_time = 0.0;
    if (pair) {
      const Pace::Embedded step_pair = pace.Butcher(done, t, step.size, pace_start);
      t_next = step_pair.time;
      error = std::abs(step_pair.error);
      segment_time = t_next - t;
    } else {
      // One step over step.size against two over half of it.
      // After a rejected step, the retry over half of it from the same point is the half step
      // already taken: three current model calls fewer.
      const double t_full =
          step.size == retry_size ? retry_time : pace.Step(done, t, step.size, pace_start);
      const double t_half = pace.Step(done, t, 0.5 * step.size, pace_start);
      retry_size = 0.5 * step.size;
      retry_time = t_half;
      const double t_halves = pace.Step(done + 0.5 * step.size, t_half, 0.5 * step.size,
                                        pace.At(done + 0.5 * step.size, t_half));
      t_next = t_halves + (t_halves - t_full) / 15.0;  // Richardson: both are fourth order
      error = std::abs(t_halves - t_full);
      segment_time = t_halves - t;
    }
    if (pace.infeasible()) break;
    // Far from time 0 (Unix seconds are 1.7e9) a double resolves only ~ulp(t): an error within
    // the rounding of t is met, else the step halves to min_step on every segment.
    const double allowed = std::max(
        tol * segment_time, kRoundingUlps * std::numeric_limits<double>::epsilon() * std::abs(t));
    if (error <= allowed || step.size <= min_step) {
      t = t_next;
      done += step.size;
      retry_size = 0.0;
      if (t - t0 > max_time) return std::nullopt;
      if (done >= length) return t - t0;
      pace_start = pace.At(done, t);
      breaks.Passed(step, done, t);
      // Local error ~ h^5: grow toward the step that would just meet the tolerance. A step cut
      // short by a break says nothing about the size the control had chosen: that one is kept.
      const double ratio = error > 0.0 ? allowed / error : 32.0;
      const double grown = step.size * std::clamp(0.9 * std::pow(ratio, 0.2), 0.5, 4.0);
      h = std::max(min_step, step.ends_on_break() ? std::max(h, grown) : grown);
    } else {
      h = std::max(min_step, 0.5 * step.size);
    }
  }
  return std::nullopt;
}

}  // namespace zermelo::core
