// Homing (core/spread/homing.h) and the ETA spread's members that use it: a cross band stronger
// than the glider that cannot be held but is homed through (checked against an independent
// fine-step integration), a current that wins outright, land in the way of the drift, the same
// members on any pool, and a bad capture radius.
#include "core/spread/homing.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/common/thread_pool.h"
#include "core/field/analytic_fields.h"
#include "core/graph/obstacles.h"
#include "core/route/leg_flight.h"
#include "core/spread/eta_spread.h"

namespace zermelo::core {
namespace {

using ::testing::HasSubstr;

constexpr double kSpeed = 0.3;
constexpr double kPeak = 0.5;  // the band's peak current, north: stronger than the glider
constexpr double kMiddle = 50000.0;
constexpr double kWidth = 5000.0;  // its e-folding half-width

// v = kPeak exp(-((x - kMiddle) / kWidth)^2) north, steady: a smooth band across an east leg.
class CrossBand final : public CurrentField {
 public:
  Vec2 Velocity(const Vec2& p, double /*depth_m*/, double /*t*/) const override {
    const double s = (p.x() - kMiddle) / kWidth;
    return {0.0, kPeak * std::exp(-s * s)};
  }
  CurrentSample VelocityAndGradient(const Vec2& p, double depth_m, double t) const override {
    CurrentSample out;
    out.velocity = Velocity(p, depth_m, t);
    out.gradient.v_x = -2.0 * (p.x() - kMiddle) / (kWidth * kWidth) * out.velocity.y();
    return out;
  }
  double SpeedBound(const Box& /*area*/, const TimeWindow& /*window*/) const override {
    return kPeak;
  }
  Box Domain() const override { return {Vec2(0.0, 0.0), Vec2(100000.0, 100000.0)}; }
  TimeWindow Span() const override {
    return {-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  }
};

EtaErrorModel ZeroModel() {
  EtaErrorModel m;
  m.speed_error = 0.0;
  m.current_scale_sd = 0.0;
  m.rotation_sd_deg = 0.0;
  m.time_offset_sd_s = 0.0;
  m.perturbation_mps = 0.0;
  return m;
}

const std::vector<Vec2> kRoute{Vec2(10000.0, 50000.0), Vec2(90000.0, 50000.0)};
constexpr double kStill = 80000.0 / kSpeed;  // the leg's time in still water

// The same steering written out again, integrated with fixed 1 s midpoint steps (tens of
// thousands of steps, against the homing's adaptive RK4): the arrival within `radius`.
double FineStepArrival(const CurrentField& field, const Vec2& from, const Vec2& to, double radius) {
  const auto velocity = [&](const Vec2& p) {
    const Vec2 w = field.Velocity(p, 0.0, 0.0);
    const Vec2 e = (to - p).normalized();
    const double cross = e.x() * w.y() - e.y() * w.x();
    const double crab = std::clamp(cross / kSpeed, -std::sqrt(0.75), std::sqrt(0.75));
    const Vec2 u = kSpeed * (std::sqrt(1.0 - crab * crab) * e - crab * Vec2(-e.y(), e.x()));
    return Vec2(u + w);
  };
  const double dt = 1.0;
  Vec2 p = from;
  double t = 0.0;
  while ((to - p).norm() > radius && t < 10.0 * kStill) {
    p += dt * velocity(p + 0.5 * dt * velocity(p));
    t += dt;
  }
  return t;
}

// RK4 steps of 1 % and 0.1 % of the leg arrive at 322814.4 s and 322814.2 s, the 1 s midpoint steps
// at 322815 s: the continuous steering makes the arrival independent of the step.
TEST(HomingTest, ABandTooStrongToHoldIsHomedThrough) {
  const CrossBand band;
  FlightContext context;
  context.field = &band;
  context.cost.speed = kSpeed;
  ASSERT_FALSE(FlyPolyline(kRoute, 0.0, context));  // the leg cannot be held: the plan fails
  const HomingProblem problem{&band, nullptr, kSpeed, 0.0, 100.0};
  const HomingResult homed = Home(problem, kRoute[0], kRoute[1], 0.0, 10.0 * kStill);
  ASSERT_EQ(homed.outcome, HomingOutcome::kCaptured) << HomingOutcomeName(homed.outcome);
  EXPECT_NEAR((homed.position - kRoute[1]).norm(), 100.0, 1e-6);
  const double fine = FineStepArrival(band, kRoute[0], kRoute[1], 100.0);
  EXPECT_NEAR(homed.time, fine, 2.0);  // the fine steps' own resolution is 1 s
  // Pushed off the line, it flies farther than the line and no faster than in still water.
  EXPECT_GT(homed.time, kStill - 100.0 / kSpeed);
  // The spread's zero-error member is that homing.
  EtaSpreadOptions options;
  options.members = 3;
  options.model = ZeroModel();
  const Result<EtaSpread> spread = FlyEtaSpread(kRoute, 0.0, kStill, context, options, nullptr);
  ASSERT_TRUE(spread.ok()) << spread.status().ToString();
  EXPECT_EQ(spread->arrival.failed, 0);
  for (const double t : spread->member_arrivals) EXPECT_DOUBLE_EQ(t, homed.time);
  // A smaller capture radius arrives later, by about the extra distance at the final speed.
  options.capture_radius = 10.0;
  const Result<EtaSpread> closer = FlyEtaSpread(kRoute, 0.0, kStill, context, options, nullptr);
  ASSERT_TRUE(closer.ok());
  EXPECT_NEAR(closer->member_arrivals[0] - homed.time, 90.0 / kSpeed, 5.0);
}

TEST(HomingTest, ACurrentThatWinsCannotFly) {
  // Uniform 0.5 m/s north against 0.3 m/s: the waypoint east lies outside the cone the glider can
  // reach (half-angle asin(0.3 / 0.5) around north), so no steering arrives.
  const UniformCurrent north(Vec2(0.0, kPeak), Box{Vec2(0.0, 0.0), Vec2(100000.0, 100000.0)});
  const HomingProblem problem{&north, nullptr, kSpeed, 0.0, 100.0};
  const HomingResult homed = Home(problem, kRoute[0], kRoute[1], 0.0, 10.0 * kStill);
  EXPECT_EQ(homed.outcome, HomingOutcome::kLeftDomain) << HomingOutcomeName(homed.outcome);
  EXPECT_GE(homed.position.y(), 100000.0);
  const UniformCurrent wide(Vec2(0.0, kPeak), Box{Vec2(-1e9, -1e9), Vec2(1e9, 1e9)});
  const HomingProblem open{&wide, nullptr, kSpeed, 0.0, 100.0};
  EXPECT_EQ(Home(open, kRoute[0], kRoute[1], 0.0, 2.0 * kStill).outcome, HomingOutcome::kTimeCap);
  FlightContext context;
  context.field = &north;
  context.cost.speed = kSpeed;
  EtaSpreadOptions options;
  options.members = 4;
  options.model = ZeroModel();
  const Result<EtaSpread> spread = FlyEtaSpread(kRoute, 0.0, kStill, context, options, nullptr);
  ASSERT_TRUE(spread.ok());
  EXPECT_EQ(spread->arrival.failed, 4);
  for (const double t : spread->member_arrivals) EXPECT_TRUE(std::isinf(t));
}

TEST(HomingTest, LandInTheDriftStopsTheMember) {
  const CrossBand band;
  // A disc north of the line at the band, 500 m clear of the planned leg: the drift meets it.
  const DiscObstacles land({Disc{Vec2(kMiddle, 50500.0 + 20000.0), 20000.0}});
  ASSERT_FALSE(land.SegmentBlocked(kRoute[0], kRoute[1]));
  const HomingProblem problem{&band, &land, kSpeed, 0.0, 100.0};
  const HomingResult homed = Home(problem, kRoute[0], kRoute[1], 0.0, 10.0 * kStill);
  EXPECT_EQ(homed.outcome, HomingOutcome::kBlocked) << HomingOutcomeName(homed.outcome);
  EXPECT_FALSE(land.PointBlocked(homed.position));  // it stops at the shore, not inside
  EXPECT_GT(homed.position.y(), 50000.0);           // pushed north off the line
  FlightContext context;
  context.field = &band;
  context.obstacles = &land;
  context.cost.speed = kSpeed;
  EtaSpreadOptions options;
  options.members = 2;
  options.model = ZeroModel();
  const Result<EtaSpread> spread = FlyEtaSpread(kRoute, 0.0, kStill, context, options, nullptr);
  ASSERT_TRUE(spread.ok());
  EXPECT_EQ(spread->arrival.failed, 2);
}

TEST(HomingTest, HomingMembersAreTheSameOnAnyPool) {
  const CrossBand band;
  FlightContext context;
  context.field = &band;
  context.cost.speed = kSpeed;
  EtaSpreadOptions options;  // every error at once, scaled to this field
  options.members = 24;
  options.seed = 7;
  options.model.time_offset_sd_s = 0.0;
  options.model.perturbation_length = 10000.0;
  ThreadPool one(1);
  ThreadPool two(2);
  const Result<EtaSpread> on_one = FlyEtaSpread(kRoute, 0.0, kStill, context, options, &one);
  const Result<EtaSpread> on_two = FlyEtaSpread(kRoute, 0.0, kStill, context, options, &two);
  ASSERT_TRUE(on_one.ok() && on_two.ok());
  EXPECT_EQ(on_one->member_arrivals, on_two->member_arrivals);
  EXPECT_LT(on_one->arrival.failed, 24);  // members home through the band
}

TEST(HomingTest, ABadCaptureRadiusIsNamed) {
  EtaSpreadOptions o;
  o.capture_radius = 0.0;
  EXPECT_THAT(o.Validate().message(), HasSubstr("capture_radius:"));
  o.capture_radius = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT(o.Validate().message(), HasSubstr("capture_radius:"));
}

}  // namespace
}  // namespace zermelo::core
