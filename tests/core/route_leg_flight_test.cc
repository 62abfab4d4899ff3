#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include <boost/numeric/odeint/integrate/integrate_adaptive.hpp>
#include <boost/numeric/odeint/stepper/generation.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>
#include <gtest/gtest.h>

#include "core/field/analytic_fields.h"
#include "core/graph/obstacles.h"
#include "core/route/leg_flight.h"
#include "tests/core/route_test_util.h"

namespace zermelo::core {
namespace {

const Box kBox{Vec2(-20, -20), Vec2(20, 20)};

// A uniform current that only has data during [0, end].
class ShortLivedCurrent final : public CurrentField {
 public:
  ShortLivedCurrent(Vec2 w, double end) : inner_(std::move(w), kBox), end_(end) {}
  Vec2 Velocity(const Vec2& p, double depth_m, double t) const override {
    return inner_.Velocity(p, depth_m, t);
  }
  CurrentSample VelocityAndGradient(const Vec2& p, double depth_m, double t) const override {
    return inner_.VelocityAndGradient(p, depth_m, t);
  }
  double SpeedBound(const Box& area, const TimeWindow& window) const override {
    return inner_.SpeedBound(area, window);
  }
  Box Domain() const override { return kBox; }
  TimeWindow Span() const override { return {0.0, end_}; }

 private:
  UniformCurrent inner_;
  double end_;
};

// Ground speed along the unit vector e in the uniform current w: the closed form.
double ClosedFormGroundSpeed(const Vec2& e, const Vec2& w, double speed) {
  const double along = e.dot(w);
  return along + std::sqrt(along * along + speed * speed - w.squaredNorm());
}

// Independent reference for one leg: dt/ds = 1 / s integrated by Dormand-Prince at 1e-12,
// straight from the field.
double ReferenceLegTime(const CurrentField& field, const Vec2& a, const Vec2& b, double t0,
                        double speed) {
  namespace odeint = boost::numeric::odeint;
  const double length = (b - a).norm();
  const Vec2 e = (b - a) / length;
  const auto pace = [&](const double& t, double& dt_ds, double s) {
    const Vec2 w = field.Velocity(a + s * e, 0, t);
    const double along = e.dot(w);
    dt_ds = 1.0 / (along + std::sqrt(along * along + speed * speed - w.squaredNorm()));
  };
  double t = t0;
  odeint::integrate_adaptive(
      odeint::make_controlled<odeint::runge_kutta_dopri5<double>>(1e-12, 1e-12), pace, t, 0.0,
      length, length / 64);
  return t - t0;
}

double CompassDeg(const Vec2& v) {
  const double deg = std::atan2(v.x(), v.y()) * 180.0 / std::numbers::pi;
  return deg < 0.0 ? deg + 360.0 : deg;
}

TEST(FlyPolylineTest, UniformCurrentIsDistanceOverGroundSpeedPerLeg) {
  const Vec2 w(0.15, -0.1);
  const UniformCurrent current(w, kBox);
  FlightContext context;
  context.field = &current;
  context.cost.speed = 0.5;
  const std::vector<Vec2> points = {Vec2(0, 0), Vec2(3, 1), Vec2(-2, 4), Vec2(-2, -5), Vec2(6, -5)};
  const std::optional<std::vector<double>> times = FlyPolyline(points, 7.0, context);
  ASSERT_TRUE(times.has_value());
  ASSERT_EQ(times->size(), points.size());
  EXPECT_EQ(times->front(), 7.0);
  double t = 7.0;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const Vec2 d = points[i + 1] - points[i];
    t += d.norm() / ClosedFormGroundSpeed(d.normalized(), w, 0.5);
    EXPECT_NEAR((*times)[i + 1], t, 1e-12 * t) << "leg " << i;
  }
}

TEST(FlyPolylineTest, JetLegsAreEdgeCostsChainedAndAgreeWithAnIndependentIntegration) {
  const MeanderingJet jet;
  const FlightContext context = test_util::JetContext(jet);
  // The legs of P1's graph path: feasible, and through the strong part of the jet.
  const std::vector<Vec2> points =
      test_util::Positions(test_util::JetGraphPath(jet, test_util::kJetCases[0]));
  ASSERT_GE(points.size(), 10U);
  const std::optional<std::vector<double>> times = FlyPolyline(points, 0.0, context);
  ASSERT_TRUE(times.has_value());
  FieldProbe probe(jet);
  EdgeCost cost(context.cost, probe);
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const double t0 = (*times)[i];
    const std::optional<double> leg = cost.TravelTime(points[i], points[i + 1], t0);
    ASSERT_TRUE(leg.has_value());
    EXPECT_EQ((*times)[i + 1], t0 + *leg) << "leg " << i;
    // EdgeCost's documented accuracy on jet edges is 3.4e-6 relative at worst.
    const double reference = ReferenceLegTime(jet, points[i], points[i + 1], t0, 0.5);
    EXPECT_NEAR(*leg, reference, 4e-6 * reference) << "leg " << i;
  }
}

TEST(FlyPolylineTest, BlockedHeldBackLateOrOutsideLegsAreInfeasible) {
  const UniformCurrent still(Vec2::Zero(), kBox);
  FlightContext context;
  context.field = &still;
  const DiscObstacles island({{Vec2(2, 0), 0.5}});
  context.obstacles = &island;
  EXPECT_FALSE(FlyPolyline({Vec2(0, 0), Vec2(4, 0)}, 0.0, context).has_value());
  EXPECT_TRUE(FlyPolyline({Vec2(0, 0), Vec2(2, 2), Vec2(4, 0)}, 0.0, context).has_value());
  EXPECT_FALSE(FlyPolyline({Vec2(0, 0), Vec2(30, 0)}, 0.0, context).has_value());  // outside

  const UniformCurrent against(Vec2(-0.6, 0), kBox);  // faster than the vehicle
  context.field = &against;
  context.obstacles = nullptr;
  EXPECT_FALSE(FlyPolyline({Vec2(0, 0), Vec2(4, 0)}, 0.0, context).has_value());

  // 4 units at 0.5 take 8: inside a span ending at 8.5, not one ending at 7.5.
  const ShortLivedCurrent long_span(Vec2::Zero(), 8.5);
  const ShortLivedCurrent short_span(Vec2::Zero(), 7.5);
  context.field = &long_span;
  EXPECT_TRUE(FlyPolyline({Vec2(0, 0), Vec2(4, 0)}, 0.0, context).has_value());
  context.field = &short_span;
  EXPECT_FALSE(FlyPolyline({Vec2(0, 0), Vec2(4, 0)}, 0.0, context).has_value());
}

TEST(DescribeLegsTest, UniformCurrentMatchesTheClosedForm) {
  const Vec2 w(0.1, -0.2);
  const double speed = 0.5;
  const UniformCurrent current(w, kBox);
  FlightContext context;
  context.field = &current;
  context.cost.speed = speed;
  // North, east, south-west, west and a skew leg.
  const std::vector<Vec2> points = {Vec2(0, 0), Vec2(0, 3),  Vec2(4, 3),
                                    Vec2(1, 0), Vec2(-5, 0), Vec2(-2, 7)};
  const Result<std::vector<PlanLeg>> legs = DescribeLegs(points, 2.0, context);
  ASSERT_TRUE(legs.ok()) << legs.status().ToString();
  ASSERT_EQ(legs->size(), points.size() - 1);
  const std::vector<double> times = *FlyPolyline(points, 2.0, context);
  for (std::size_t i = 0; i < legs->size(); ++i) {
    const PlanLeg& leg = (*legs)[i];
    const Vec2 d = points[i + 1] - points[i];
    const Vec2 e = d.normalized();
    const double ground = ClosedFormGroundSpeed(e, w, speed);
    // Holding the line: the velocity through the water is ground * e - w.
    const Vec2 water = ground * e - w;
    EXPECT_NEAR(water.norm(), speed, 1e-12);
    EXPECT_NEAR(leg.duration, d.norm() / ground, 1e-12) << "leg " << i;
    EXPECT_EQ(leg.duration, times[i + 1] - times[i]) << "leg " << i;
    EXPECT_NEAR(leg.distance, d.norm(), 1e-12);
    EXPECT_NEAR(leg.course_deg, CompassDeg(d), 1e-9) << "leg " << i;
    EXPECT_NEAR(leg.heading_deg, CompassDeg(water), 1e-6) << "leg " << i;
    EXPECT_GE(leg.heading_deg, 0.0);
    EXPECT_LT(leg.heading_deg, 360.0);
    EXPECT_NEAR(leg.mean_current.x(), w.x(), 1e-9);
    EXPECT_NEAR(leg.mean_current.y(), w.y(), 1e-9);
  }
  EXPECT_NEAR((*legs)[0].course_deg, 0.0, 1e-12);
  EXPECT_NEAR((*legs)[1].course_deg, 90.0, 1e-12);
  EXPECT_NEAR((*legs)[2].course_deg, 225.0, 1e-12);
  EXPECT_NEAR((*legs)[3].course_deg, 270.0, 1e-12);
}

TEST(DescribeLegsTest, JetLegsAreConsistentWithTheirFlight) {
  const MeanderingJet jet;
  const FlightContext context = test_util::JetContext(jet);
  const std::vector<Vec2> points =
      test_util::Positions(test_util::JetGraphPath(jet, test_util::kJetCases[0]));
  ASSERT_GE(points.size(), 10U);
  const Result<std::vector<PlanLeg>> legs = DescribeLegs(points, 0.0, context);
  ASSERT_TRUE(legs.ok()) << legs.status().ToString();
  const std::vector<double> times = *FlyPolyline(points, 0.0, context);
  for (std::size_t i = 0; i < legs->size(); ++i) {
    const PlanLeg& leg = (*legs)[i];
    EXPECT_EQ(leg.duration, times[i + 1] - times[i]);
    // Over ground = through water + current, on average too: displacement / duration.
    const Vec2 d = points[i + 1] - points[i];
    const Vec2 water = d / leg.duration - leg.mean_current;
    // The mean of vectors of length V is at most V long, and the heading is its direction.
    EXPECT_LE(water.norm(), 0.5 * (1 + 1e-6)) << "leg " << i;
    EXPECT_GT(water.norm(), 0.1) << "leg " << i;
    EXPECT_NEAR(leg.heading_deg, CompassDeg(water), 1e-4) << "leg " << i;
  }
  // A short leg's mean current is the current around its middle.
  const Vec2 a(3.0, 0.5);
  const Vec2 b(3.01, 0.5);
  const Result<std::vector<PlanLeg>> short_leg = DescribeLegs({a, b}, 1.0, context);
  ASSERT_TRUE(short_leg.ok());
  const Vec2 mid = jet.Velocity(0.5 * (a + b), 0, 1.0 + 0.5 * (*short_leg)[0].duration);
  EXPECT_NEAR(((*short_leg)[0].mean_current - mid).norm(), 0.0, 1e-5);
}

TEST(DescribeLegsTest, ErrorsNameTheField) {
  const UniformCurrent still(Vec2::Zero(), kBox);
  FlightContext context;
  context.field = &still;
  const Result<std::vector<PlanLeg>> one = DescribeLegs({Vec2(0, 0)}, 0.0, context);
  EXPECT_EQ(one.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(one.status().message().find("points"), std::string::npos);

  const DiscObstacles island({{Vec2(2, 0), 0.5}});
  context.obstacles = &island;
  const Result<std::vector<PlanLeg>> blocked =
      DescribeLegs({Vec2(0, 3), Vec2(0, 0), Vec2(4, 0)}, 0.0, context);
  EXPECT_EQ(blocked.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(blocked.status().message().find("leg 1"), std::string::npos);

  const Result<std::vector<PlanLeg>> outside =
      DescribeLegs({Vec2(0, 3), Vec2(50, 0)}, 0.0, context);
  EXPECT_EQ(outside.status().code(), StatusCode::kOutOfRange);

  const ShortLivedCurrent short_span(Vec2::Zero(), 7.5);
  context.field = &short_span;
  context.obstacles = nullptr;
  EXPECT_EQ(DescribeLegs({Vec2(0, 0), Vec2(4, 0)}, 0.0, context).status().code(),
            StatusCode::kOutOfRange);

  context.field = nullptr;
  const Result<std::vector<PlanLeg>> no_field = DescribeLegs({Vec2(0, 0), Vec2(1, 0)}, 0, context);
  EXPECT_EQ(no_field.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(no_field.status().message().find("field"), std::string::npos);

  context.field = &still;
  context.depth_m = -1;
  const Result<std::vector<PlanLeg>> depth = DescribeLegs({Vec2(0, 0), Vec2(1, 0)}, 0, context);
  EXPECT_NE(depth.status().message().find("depth_m"), std::string::npos);
}

}  // namespace
}  // namespace zermelo::core
