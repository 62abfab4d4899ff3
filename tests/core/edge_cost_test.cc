#include "core/cost/edge_cost.h"

#include <cmath>
#include <cstdio>

#include <boost/numeric/odeint/integrate/integrate_adaptive.hpp>
#include <boost/numeric/odeint/stepper/generation.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>
#include <gtest/gtest.h>

#include "core/field/analytic_fields.h"

namespace zermelo::core {
namespace {

const Box kBox{Vec2(-100, -100), Vec2(100, 100)};

// Whether the vehicle holds the line a -> b at t0 with a ground speed of at least `margin` * V at
// every one of 400 points: the edges on which a high-accuracy comparison is well conditioned.
bool WellConditioned(const CurrentField& field, const Vec2& a, const Vec2& b, double t0,
                     double speed, double margin) {
  const Vec2 e = (b - a).normalized();
  for (int i = 0; i <= 400; ++i) {
    const Vec2 p = a + (b - a) * (i / 400.0);
    const std::optional<double> s = GroundSpeed(e, field.Velocity(p, 0, t0), speed);
    if (!s || *s < margin * speed) return false;
  }
  return true;
}

// Independent reference: integrate dt/ds = 1 / s(x(s), t) with Boost's Dormand-Prince 5(4) at
// 1e-13, straight from the field (no EdgeCost code involved). NaN when the line is infeasible
// or nearly so.
double ReferenceEdgeTime(const CurrentField& field, const Vec2& a, const Vec2& b, double t0,
                         double speed) {
  namespace odeint = boost::numeric::odeint;
  const double length = (b - a).norm();
  const Vec2 e = (b - a) / length;
  bool feasible = true;
  const auto pace = [&](const double& t, double& dt_ds, double s) {
    const Vec2 w = field.Velocity(a + s * e, 0, t);
    const double along = e.dot(w);
    const double disc = along * along + speed * speed - w.squaredNorm();
    const double ground = disc >= 0 ? along + std::sqrt(disc) : -1;
    // Below a tenth of V the comparison is ill-conditioned (and slow): leave such edges out.
    if (ground < 0.1 * speed) feasible = false;
    dt_ds = feasible ? 1.0 / ground : 0.0;
  };
  double t = t0;
  odeint::integrate_adaptive(
      odeint::make_controlled<odeint::runge_kutta_dopri5<double>>(1e-13, 1e-13), pace, t, 0.0,
      length, length / 64);
  return feasible ? t - t0 : std::nan("");
}

TEST(GroundSpeedTest, StillWaterIsTheSpeedThroughWater) {
  EXPECT_DOUBLE_EQ(*GroundSpeed(Vec2(1, 0), Vec2::Zero(), 0.5), 0.5);
}

TEST(GroundSpeedTest, FollowingAndCrossCurrents) {
  EXPECT_DOUBLE_EQ(*GroundSpeed(Vec2(1, 0), Vec2(0.2, 0), 0.5), 0.7);
  EXPECT_DOUBLE_EQ(*GroundSpeed(Vec2(1, 0), Vec2(-0.2, 0), 0.5), 0.3);
  // Cross current 0.3 with V = 0.5: the vehicle crabs, 0.4 along the line.
  EXPECT_NEAR(*GroundSpeed(Vec2(1, 0), Vec2(0, 0.3), 0.5), 0.4, 1e-15);
}

TEST(GroundSpeedTest, InfeasibleWhenDiscriminantNegativeOrSpeedNotPositive) {
  // Cross current stronger than the vehicle: no real intersection.
  EXPECT_FALSE(GroundSpeed(Vec2(1, 0), Vec2(0, 0.6), 0.5).has_value());
  // Head current stronger than the vehicle: the intersection is behind, s < 0.
  EXPECT_FALSE(GroundSpeed(Vec2(1, 0), Vec2(-0.6, 0), 0.5).has_value());
  // Exactly as strong: s = 0, the vehicle stands still.
  EXPECT_FALSE(GroundSpeed(Vec2(1, 0), Vec2(-0.5, 0), 0.5).has_value());
}

TEST(EdgeCostTest, StillWaterTimeIsDistanceOverSpeed) {
  const UniformCurrent still(Vec2::Zero(), kBox);
  FieldProbe probe(still);
  EdgeCost cost({.speed = 0.5}, probe);
  EXPECT_NEAR(*cost.TravelTime(Vec2(0, 0), Vec2(3, 4), 0.0), 10.0, 1e-12);
  EXPECT_EQ(cost.calls(), 1U);
}

TEST(EdgeCostTest, UniformCurrentMatchesClosedForm) {
  const Vec2 w(0.15, -0.25);
  const UniformCurrent uniform(w, kBox);
  FieldProbe probe(uniform);
  EdgeCost cost({.speed = 0.4}, probe);
  const Vec2 a(1, 2);
  const Vec2 b(-2, 6);
  const Vec2 e = (b - a).normalized();
  const double s = e.dot(w) + std::sqrt(std::pow(e.dot(w), 2) + 0.16 - w.squaredNorm());
  EXPECT_NEAR(*cost.TravelTime(a, b, 3.0), (b - a).norm() / s, 1e-12);
}

TEST(EdgeCostTest, InfeasibleEdgeHasNoTime) {
  const UniformCurrent strong(Vec2(0, 1.0), kBox);
  FieldProbe probe(strong);
  EdgeCost cost({.speed = 0.5}, probe);
  EXPECT_FALSE(cost.TravelTime(Vec2(0, 0), Vec2(1, 0), 0.0).has_value());
}

TEST(EdgeCostTest, EdgeThatMeetsAnInfeasiblePatchMidwayIsInfeasible) {
  // A northward edge across the jet: both ends lie in weak current, but the core (|w| ~ 1 > V,
  // flowing across the edge) cannot be crossed holding the line.
  const MeanderingJet jet;
  const Vec2 a(5.0, -3.5);
  const Vec2 b(5.0, 3.5);
  const Vec2 north(0, 1);
  ASSERT_TRUE(GroundSpeed(north, jet.Velocity(a, 0, 0), 0.5).has_value());
  ASSERT_TRUE(GroundSpeed(north, jet.Velocity(b, 0, 0), 0.5).has_value());
  FieldProbe probe(jet);
  EdgeCost cost({.speed = 0.5}, probe);
  EXPECT_FALSE(cost.TravelTime(a, b, 0.0).has_value());
}

TEST(EdgeCostTest, JetEdgesMatchAnIndependentHighAccuracyIntegration) {
  const MeanderingJet jet;
  FieldProbe probe(jet);
  EdgeCost cost({.speed = 0.5}, probe);
  int compared = 0;
  double worst = 0;
  double sum = 0;
  for (double t0 : {0.0, 3.3, 9.1}) {
    for (int i = 0; i < 5; ++i) {
      for (int j = 0; j < 9; ++j) {
        const double x = 0.4 + 1.7 * i;
        const double y = -3.6 + 0.8 * j;
        for (const Vec2& step : {Vec2(1.2, 0.4), Vec2(-0.4, 1.2), Vec2(0.8, -1.2), Vec2(0.4, 0)}) {
          const Vec2 a(x, y);
          if (!WellConditioned(jet, a, a + step, t0, 0.5, 0.2)) continue;
          const double reference = ReferenceEdgeTime(jet, a, a + step, t0, 0.5);
          const std::optional<double> time = cost.TravelTime(a, a + step, t0);
          if (std::isnan(reference)) continue;  // infeasible later on, as time goes by
          ASSERT_TRUE(time.has_value()) << a.transpose() << " t0=" << t0;
          const double error = std::abs(*time - reference) / reference;
          worst = std::max(worst, error);
          sum += error;
          ++compared;
        }
      }
    }
  }
  EXPECT_GT(compared, 150);
  // The default tolerance is 1e-5 per segment; after Richardson extrapolation the edge time is
  // within that of the true time, and on average far closer.
  EXPECT_LT(worst, 1e-5);
  EXPECT_LT(sum / compared, 5e-7);
  std::printf("jet edges: %d compared, worst relative error %.2e, mean %.2e\n", compared, worst,
              sum / compared);
}

TEST(EdgeCostTest, TighterToleranceIsMoreAccurate) {
  const MeanderingJet jet;
  const Vec2 a(3.0, 0.4);
  const Vec2 b(4.2, 0.8);
  const double reference = ReferenceEdgeTime(jet, a, b, 1.0, 0.5);
  FieldProbe probe(jet);
  EdgeCost tight({.speed = 0.5, .relative_tolerance = 1e-9}, probe);
  EXPECT_NEAR(*tight.TravelTime(a, b, 1.0), reference, 1e-10 * reference);
}

TEST(EdgeCostTest, StopsEarlyPastMaxTime) {
  const UniformCurrent still(Vec2::Zero(), kBox);
  FieldProbe probe(still);
  EdgeCost cost({.speed = 0.5}, probe);
  EXPECT_FALSE(cost.TravelTime(Vec2(0, 0), Vec2(10, 0), 0.0, 5.0).has_value());
  EXPECT_TRUE(cost.TravelTime(Vec2(0, 0), Vec2(10, 0), 0.0, 25.0).has_value());
}

TEST(EdgeCostOptionsTest, RejectsNonPositiveSpeedAndBadTolerance) {
  EXPECT_EQ(EdgeCostOptions{.speed = -1}.Validate().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(EdgeCostOptions{.speed = std::nan("")}.Validate().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(EdgeCostOptions{.relative_tolerance = 0}.Validate().code(),
            StatusCode::kInvalidArgument);
  EXPECT_TRUE(EdgeCostOptions{}.Validate().ok());
}

}  // namespace
}  // namespace zermelo::core
