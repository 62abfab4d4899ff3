#include "core/field/analytic_fields.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

namespace zermelo::core {
namespace {

// Central differences of the velocity, to check the analytic gradient.
VelocityGradient FiniteDifferenceGradient(const CurrentField& field, const Vec2& p, double t) {
  constexpr double kH = 1e-6;
  const Vec2 dx =
      (field.Velocity(p + Vec2(kH, 0), 0, t) - field.Velocity(p - Vec2(kH, 0), 0, t)) / (2 * kH);
  const Vec2 dy =
      (field.Velocity(p + Vec2(0, kH), 0, t) - field.Velocity(p - Vec2(0, kH), 0, t)) / (2 * kH);
  return {dx.x(), dy.x(), dx.y(), dy.y()};
}

TEST(MeanderingJetTest, GradientMatchesFiniteDifferences) {
  const MeanderingJet jet;
  for (double t : {0.0, 2.5, 7.9}) {
    for (int i = 0; i < 14; ++i) {
      for (int j = 0; j < 20; ++j) {
        const double x = 0.1 + 0.73 * i;
        const double y = -3.9 + 0.41 * j;
        const Vec2 p(x, y);
        const VelocityGradient analytic = jet.VelocityAndGradient(p, 0, t).gradient;
        const VelocityGradient numeric = FiniteDifferenceGradient(jet, p, t);
        EXPECT_NEAR(analytic.u_x, numeric.u_x, 1e-7) << x << "," << y << "," << t;
        EXPECT_NEAR(analytic.u_y, numeric.u_y, 1e-7) << x << "," << y << "," << t;
        EXPECT_NEAR(analytic.v_x, numeric.v_x, 1e-7) << x << "," << y << "," << t;
        EXPECT_NEAR(analytic.v_y, numeric.v_y, 1e-7) << x << "," << y << "," << t;
      }
    }
  }
}

TEST(MeanderingJetTest, VelocityIsMinusStreamFunctionGradientRotated) {
  // u = -dphi/dy and v = dphi/dx with phi from DESIGN.md, by finite differences of phi itself.
  const MeanderingJet jet;
  const auto phi = [](double x, double y, double t) {
    const double b = 1.2 + 0.3 * std::cos(0.4 * t + M_PI / 2);
    const double xi = 0.84 * (x - 0.12 * t);
    return 1 - std::tanh((y - b * std::cos(xi)) /
                         std::sqrt(1 + 0.84 * 0.84 * b * b * std::sin(xi) * std::sin(xi)));
  };
  constexpr double kH = 1e-6;
  for (const Vec2& p : {Vec2(1.2, -2.0), Vec2(5.0, 1.1), Vec2(8.8, 2.0), Vec2(3.3, 0.2)}) {
    const double t = 1.7;
    const Vec2 w = jet.Velocity(p, 0, t);
    EXPECT_NEAR(w.x(), -(phi(p.x(), p.y() + kH, t) - phi(p.x(), p.y() - kH, t)) / (2 * kH), 1e-8);
    EXPECT_NEAR(w.y(), (phi(p.x() + kH, p.y(), t) - phi(p.x() - kH, p.y(), t)) / (2 * kH), 1e-8);
  }
}

TEST(MeanderingJetTest, IsDivergenceFree) {
  const MeanderingJet jet;
  for (int i = 0; i < 9; ++i) {
    const double x = 0.3 + 1.1 * i;
    const VelocityGradient g = jet.VelocityAndGradient(Vec2(x, 0.4 * x - 2), 0, x).gradient;
    EXPECT_NEAR(g.u_x + g.v_y, 0.0, 1e-12);
  }
}

TEST(MeanderingJetTest, SpeedBoundIsAboveEverySampledSpeedAndTight) {
  const MeanderingJet jet;
  const double bound = jet.SpeedBound(jet.Domain(), {0, 100});
  double max_speed = 0;
  // One period of B(t) (2 pi / omega = 15.7) covers every amplitude.
  for (int it = 0; it < 32; ++it) {
    for (int ix = 0; ix <= 200; ++ix) {
      for (int iy = 0; iy <= 800; ++iy) {
        const Vec2 p(0.05 * ix, -4 + 0.01 * iy);
        max_speed = std::max(max_speed, jet.Velocity(p, 0, 0.5 * it).norm());
      }
    }
  }
  EXPECT_GE(bound, max_speed);
  EXPECT_LT(bound, max_speed * 1.03);  // loose bounds make A* slow
}

TEST(LinearShearTest, VelocityGradientAndBound) {
  const LinearShear shear(0.1, 0.2, {Vec2(0, -2), Vec2(5, 3)});
  const CurrentSample s = shear.VelocityAndGradient(Vec2(1, 2), 0, 0);
  EXPECT_DOUBLE_EQ(s.velocity.x(), 0.5);
  EXPECT_DOUBLE_EQ(s.velocity.y(), 0.0);
  EXPECT_DOUBLE_EQ(s.gradient.u_y, 0.2);
  EXPECT_DOUBLE_EQ(shear.SpeedBound({Vec2(0, -2), Vec2(5, 3)}, {0, 1}), 0.7);
}

TEST(UniformCurrentTest, SameEverywhere) {
  const UniformCurrent uniform(Vec2(0.3, -0.1), {Vec2(0, 0), Vec2(1, 1)});
  EXPECT_EQ(uniform.Velocity(Vec2(0.2, 0.9), 0, 5), Vec2(0.3, -0.1));
  EXPECT_NEAR(uniform.SpeedBound({}, {}), std::sqrt(0.1), 1e-15);
}

}  // namespace
}  // namespace zermelo::core
