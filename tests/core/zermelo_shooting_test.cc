#include "core/control/zermelo_shooting.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <stop_token>
#include <utility>

#include <gtest/gtest.h>

#include "core/control/zermelo_dynamics.h"
#include "core/field/analytic_fields.h"
#include "tests/support/jet_cases.h"

namespace zermelo::core {
namespace {

const Box kWideBox{Vec2(-10.0, -10.0), Vec2(10.0, 10.0)};

// Re-flies an extremal with a fixed-step classic RK4, independent of the solver's stepper.
NavigationState ReflyRk4(const CurrentField& field, const Vec2& start, double heading, double t0,
                         double duration, double speed, int steps) {
  NavigationState state{start, heading};
  const double h = duration / steps;
  const auto rate = [&](const NavigationState& s, double t) {
    return ZermeloRate(s, field.VelocityAndGradient(s.position, 0.0, t), speed);
  };
  const auto advance = [](const NavigationState& s, const NavigationRate& r, double dt) {
    return NavigationState{s.position + dt * r.velocity, s.heading_rad + dt * r.heading_rate};
  };
  for (int i = 0; i < steps; ++i) {
    const double t = t0 + i * h;
    const NavigationRate k1 = rate(state, t);
    const NavigationRate k2 = rate(advance(state, k1, 0.5 * h), t + 0.5 * h);
    const NavigationRate k3 = rate(advance(state, k2, 0.5 * h), t + 0.5 * h);
    const NavigationRate k4 = rate(advance(state, k3, h), t + h);
    state.position += h / 6.0 * (k1.velocity + 2.0 * k2.velocity + 2.0 * k3.velocity + k4.velocity);
    state.heading_rad +=
        h / 6.0 *
        (k1.heading_rate + 2.0 * k2.heading_rate + 2.0 * k3.heading_rate + k4.heading_rate);
  }
  return state;
}

double AngleBetween(double a, double b) {
  return std::abs(std::remainder(a - b, 2.0 * std::numbers::pi));
}

// Points run from the start to the goal in increasing time.
void ExpectWellFormedPoints(const OptimalTrajectory& path, const Vec2& start, const Vec2& goal,
                            double depart_time, double tolerance) {
  ASSERT_GE(path.points.size(), 2U);
  EXPECT_EQ(path.points.front().t, depart_time);
  EXPECT_EQ(path.points.front().position, start);
  EXPECT_NEAR(path.points.back().t - depart_time, path.travel_time, 1e-12);
  EXPECT_LE((path.points.back().position - goal).norm(), tolerance);
  for (std::size_t i = 1; i < path.points.size(); ++i) {
    EXPECT_LT(path.points[i - 1].t, path.points[i].t);
  }
}

TEST(ZermeloShootingTest, StillWaterIsStraightAtFullSpeed) {
  const UniformCurrent still(Vec2::Zero(), kWideBox);
  const Vec2 start(1.0, 2.0);
  const Vec2 goal(4.0, 6.0);  // 5 away
  ShootingOptions options;
  options.speed = 0.5;
  options.initial_headings = 16;
  const Result<OptimalTrajectory> path = SolveZermelo(still, start, goal, 3.0, options);
  ASSERT_TRUE(path.ok()) << path.status().ToString();
  EXPECT_NEAR(path->travel_time, 10.0, 1e-9);
  EXPECT_NEAR(AngleBetween(path->initial_heading_rad, std::atan2(4.0, 3.0)), 0.0, 1e-9);
  EXPECT_EQ(path->extremals_found, 1);
  ExpectWellFormedPoints(*path, start, goal, 3.0, options.goal_tolerance);
  for (const TrajectoryPoint& p : path->points) {  // on the segment
    EXPECT_NEAR(4.0 * (p.position.x() - 1.0) - 3.0 * (p.position.y() - 2.0), 0.0, 1e-9);
  }
}

TEST(ZermeloShootingTest, UniformCurrentMatchesClosedForm) {
  const Vec2 w(0.3, -0.2);
  const UniformCurrent current(w, kWideBox);
  const Vec2 start(-2.0, 1.0);
  const Vec2 goal(4.0, 3.0);
  const double speed = 0.5;
  const Vec2 e = (goal - start).normalized();
  const double ew = e.dot(w);
  const double ground = ew + std::sqrt(ew * ew + speed * speed - w.squaredNorm());
  const Vec2 through_water = ground * e - w;
  ShootingOptions options;
  options.speed = speed;
  options.initial_headings = 16;
  const Result<OptimalTrajectory> path = SolveZermelo(current, start, goal, 0.0, options);
  ASSERT_TRUE(path.ok()) << path.status().ToString();
  EXPECT_NEAR(path->travel_time, (goal - start).norm() / ground, 1e-9);
  EXPECT_NEAR(
      AngleBetween(path->initial_heading_rad, std::atan2(through_water.y(), through_water.x())),
      0.0, 1e-9);
  ExpectWellFormedPoints(*path, start, goal, 0.0, options.goal_tolerance);
  for (const TrajectoryPoint& p : path->points) {
    EXPECT_NEAR(e.x() * (p.position.y() - start.y()) - e.y() * (p.position.x() - start.x()), 0.0,
                1e-9);
    EXPECT_NEAR(AngleBetween(p.heading_rad, path->initial_heading_rad), 0.0, 1e-12);
  }
}

// u = u0 + s y, v = 0. Zermelo's law gives d(tan theta)/dt = -s, so tan theta = tan theta0 - s t,
// y = y0 + (V/s)(sec theta0 - sec theta) and, with Y = y0 + (V/s) sec theta0 and
// l(theta) = ln(sec theta + tan theta), integrating dx/dtheta = -(u0 + s y + V cos theta) /
// (s cos^2 theta) = -((u0 + s Y) sec^2 - V sec^3 + V sec) / s:
//   x = x0 - [(u0 + s Y)(tan - tan0) - (V/2)(sec tan - sec0 tan0) + (V/2)(l - l0)] / s.
TEST(ZermeloShootingTest, LinearShearMatchesZermelosClosedForm) {
  const double u0 = 0.2;
  const double s = 0.1;
  const double v = 0.5;
  const double theta0 = 0.6;
  const double duration = 6.0;
  const Vec2 start(-3.0, -1.0);
  const double theta = std::atan(std::tan(theta0) - s * duration);
  const auto sec = [](double a) { return 1.0 / std::cos(a); };
  const auto l = [&](double a) { return std::log(sec(a) + std::tan(a)); };
  const double big_y = start.y() + v / s * sec(theta0);
  const Vec2 goal(
      start.x() - ((u0 + s * big_y) * (std::tan(theta) - std::tan(theta0)) -
                   0.5 * v * (sec(theta) * std::tan(theta) - sec(theta0) * std::tan(theta0)) +
                   0.5 * v * (l(theta) - l(theta0))) /
                      s,
      big_y - v / s * sec(theta));
  const LinearShear shear(u0, s, kWideBox);
  ShootingOptions options;
  options.speed = v;
  options.initial_headings = 32;
  const Result<OptimalTrajectory> path = SolveZermelo(shear, start, goal, 1.0, options);
  ASSERT_TRUE(path.ok()) << path.status().ToString();
  EXPECT_NEAR(path->travel_time, duration, 1e-8);
  EXPECT_NEAR(AngleBetween(path->initial_heading_rad, theta0), 0.0, 1e-8);
  EXPECT_NEAR(AngleBetween(path->points.back().heading_rad, theta), 0.0, 1e-8);
  ExpectWellFormedPoints(*path, start, goal, 1.0, options.goal_tolerance);
}

using test_support::JetCase;  // t_star: T* of DESIGN.md
const JetCase kP1 = test_support::kJetP1;
const JetCase kP2 = test_support::kJetP2;
const JetCase kP3 = test_support::kJetP3;

// T* to 1e-6 (we see about 3e-10, the precision T* is quoted to), and the returned heading
// re-flown with an independent fixed-step RK4 passes through the goal at the returned time.
void ExpectReproducesJetCase(const JetCase& c) {
  SCOPED_TRACE(c.name);
  const MeanderingJet jet;
  ShootingOptions options;
  options.speed = 0.5;
  options.initial_headings = 64;  // the refinement does the rest
  const Result<OptimalTrajectory> path = SolveZermelo(jet, c.start, c.goal, c.depart_time, options);
  ASSERT_TRUE(path.ok()) << path.status().ToString();
  EXPECT_NEAR(path->travel_time, c.t_star, 1e-8);
  EXPECT_LE(path->miss_distance, options.goal_tolerance);
  EXPECT_TRUE(path->refinement_complete);
  EXPECT_GE(path->extremals_found, 1);
  ExpectWellFormedPoints(*path, c.start, c.goal, c.depart_time, options.goal_tolerance);

  const int steps = static_cast<int>(path->travel_time / 2e-3);
  const NavigationState end = ReflyRk4(jet, c.start, path->initial_heading_rad, c.depart_time,
                                       path->travel_time, options.speed, steps);
  EXPECT_LT((end.position - c.goal).norm(), 1e-6);
  EXPECT_NEAR(AngleBetween(end.heading_rad, path->points.back().heading_rad), 0.0, 1e-6);
}

TEST(ZermeloShootingTest, MeanderingJetP1) {
  ExpectReproducesJetCase(kP1);
}
TEST(ZermeloShootingTest, MeanderingJetP2) {
  ExpectReproducesJetCase(kP2);
}
TEST(ZermeloShootingTest, MeanderingJetP3) {
  ExpectReproducesJetCase(kP3);
}

// On P2 the uniform scan alone, solving only the sign changes it sees, either misses every
// extremal or settles for a slow one (46.8 with these settings); the refinement finds T*.
TEST(ZermeloShootingTest, AdaptiveRefinementFindsWhatTheScanMisses) {
  const MeanderingJet jet;
  ShootingOptions scan_only;
  scan_only.initial_headings = 64;
  scan_only.max_refinement_depth = 0;
  const Result<OptimalTrajectory> coarse =
      SolveZermelo(jet, kP2.start, kP2.goal, kP2.depart_time, scan_only);
  if (coarse.ok()) {
    EXPECT_GT(coarse->travel_time, kP2.t_star + 1.0);
    EXPECT_LE(coarse->miss_distance, scan_only.goal_tolerance);  // a real, slower extremal
  } else {
    EXPECT_EQ(coarse.status().code(), StatusCode::kNotFound);
  }

  ShootingOptions adaptive = scan_only;
  adaptive.max_refinement_depth = ShootingOptions().max_refinement_depth;
  const Result<OptimalTrajectory> fine =
      SolveZermelo(jet, kP2.start, kP2.goal, kP2.depart_time, adaptive);
  ASSERT_TRUE(fine.ok()) << fine.status().ToString();
  EXPECT_NEAR(fine->travel_time, kP2.t_star, 1e-8);
  EXPECT_GT(fine->trajectories_flown, coarse.ok() ? coarse->trajectories_flown : 0);
}

TEST(ZermeloShootingTest, UnreachableGoalIsNotFound) {
  // A current four times the vehicle's speed, straight away from the goal.
  const UniformCurrent river(Vec2(-2.0, 0.0), Box{Vec2(0.0, -5.0), Vec2(10.0, 5.0)});
  ShootingOptions options;
  options.initial_headings = 16;
  const Result<OptimalTrajectory> path =
      SolveZermelo(river, Vec2(5.0, 0.0), Vec2(8.0, 0.0), 0.0, options);
  EXPECT_EQ(path.status().code(), StatusCode::kNotFound) << path.status().ToString();
}

TEST(ZermeloShootingTest, RejectsNonFiniteInputsNamingTheField) {
  const UniformCurrent still(Vec2::Zero(), kWideBox);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const ShootingOptions options;
  const auto expect_invalid = [](const Result<OptimalTrajectory>& r, const char* field) {
    EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument) << field;
    EXPECT_NE(r.status().message().find(field), std::string::npos) << r.status().ToString();
  };
  expect_invalid(SolveZermelo(still, Vec2(nan, 0.0), Vec2(1.0, 1.0), 0.0, options), "start");
  expect_invalid(SolveZermelo(still, Vec2(0.0, 0.0), Vec2(1.0, nan), 0.0, options), "goal");
  expect_invalid(SolveZermelo(still, Vec2(0.0, 0.0), Vec2(1.0, 1.0), nan, options), "depart_time");
  ShootingOptions bad = options;
  bad.speed = nan;
  expect_invalid(SolveZermelo(still, Vec2(0.0, 0.0), Vec2(1.0, 1.0), 0.0, bad), "speed");
  bad = options;
  bad.goal_tolerance = -1.0;
  expect_invalid(SolveZermelo(still, Vec2(0.0, 0.0), Vec2(1.0, 1.0), 0.0, bad), "goal_tolerance");
  bad = options;
  bad.initial_headings = 1;
  EXPECT_EQ(bad.Validate().code(), StatusCode::kInvalidArgument);
  bad = options;
  bad.exploration_tolerance = 0.0;
  EXPECT_EQ(bad.Validate().code(), StatusCode::kInvalidArgument);
  EXPECT_TRUE(options.Validate().ok());
}

TEST(ZermeloShootingTest, StartOrGoalOutsideTheDomainIsOutOfRange) {
  const MeanderingJet jet;
  const Result<OptimalTrajectory> path =
      SolveZermelo(jet, Vec2(1.0, 0.0), Vec2(11.0, 0.0), 0.0, ShootingOptions());
  EXPECT_EQ(path.status().code(), StatusCode::kOutOfRange);
}

TEST(ZermeloShootingTest, HonoursTheStopCondition) {
  const MeanderingJet jet;
  std::stop_source source;
  source.request_stop();
  const Result<OptimalTrajectory> cancelled = SolveZermelo(
      jet, kP1.start, kP1.goal, 0.0, ShootingOptions(), StopCondition(source.get_token()));
  EXPECT_EQ(cancelled.status().code(), StatusCode::kCancelled);
  const Result<OptimalTrajectory> late =
      SolveZermelo(jet, kP1.start, kP1.goal, 0.0, ShootingOptions(),
                   StopCondition::WithDeadline(StopCondition::Clock::now()));
  EXPECT_EQ(late.status().code(), StatusCode::kDeadlineExceeded);
}

// Requests a stop once the solver has sampled the field `limit` times: a stop in mid-search.
class StoppingField final : public CurrentField {
 public:
  StoppingField(const CurrentField& inner, std::stop_source source, int limit)
      : inner_(inner), source_(std::move(source)), limit_(limit) {}
  Vec2 Velocity(const Vec2& p, double depth_m, double t) const override {
    return inner_.Velocity(p, depth_m, t);
  }
  CurrentSample VelocityAndGradient(const Vec2& p, double depth_m, double t) const override {
    if (++calls_ == limit_) source_.request_stop();
    return inner_.VelocityAndGradient(p, depth_m, t);
  }
  double SpeedBound(const Box& area, const TimeWindow& window) const override {
    return inner_.SpeedBound(area, window);
  }
  Box Domain() const override { return inner_.Domain(); }
  TimeWindow Span() const override { return inner_.Span(); }

 private:
  const CurrentField& inner_;
  mutable std::stop_source source_;
  int limit_;
  mutable int calls_ = 0;
};

TEST(ZermeloShootingTest, StopsInMidSearch) {
  const MeanderingJet jet;
  std::stop_source source;
  const StoppingField field(jet, source, 20000);
  const Result<OptimalTrajectory> path = SolveZermelo(
      field, kP2.start, kP2.goal, 0.0, ShootingOptions(), StopCondition(source.get_token()));
  EXPECT_EQ(path.status().code(), StatusCode::kCancelled);
}

TEST(ZermeloShootingTest, StartAtTheGoalTakesNoTime) {
  const MeanderingJet jet;
  const Result<OptimalTrajectory> path =
      SolveZermelo(jet, kP1.start, kP1.start, 0.0, ShootingOptions());
  ASSERT_TRUE(path.ok());
  EXPECT_EQ(path->travel_time, 0.0);
  EXPECT_EQ(path->points.size(), 1U);
}

}  // namespace
}  // namespace zermelo::core
