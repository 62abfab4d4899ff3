// EdgeCost where the vehicle barely makes way against the current: there it integrates in time
// (the Creep stepper in core/cost/edge_cost.cc). Checked against closed forms and an independent
// quadrature, and for the work a stalled edge costs.
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>
#include <utility>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/tools/roots.hpp>
#include <gtest/gtest.h>

#include "core/cost/edge_cost.h"

namespace zermelo::core {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kSpeed = 0.5;

// A current against +x, of speed opposing(x, t), the same across y.
class OpposingCurrent final : public CurrentField {
 public:
  OpposingCurrent(std::function<double(double, double)> opposing, double bound)
      : opposing_(std::move(opposing)), bound_(bound) {}

  Vec2 Velocity(const Vec2& p, double /*depth_m*/, double t) const override {
    return {-opposing_(p.x(), t), 0.0};
  }
  CurrentSample VelocityAndGradient(const Vec2& p, double depth_m, double t) const override {
    return {Velocity(p, depth_m, t), {}};  // the gradient is not used by EdgeCost
  }
  double SpeedBound(const Box& /*area*/, const TimeWindow& /*window*/) const override {
    return bound_;
  }
  Box Domain() const override { return {Vec2(-100, -100), Vec2(100, 100)}; }
  TimeWindow Span() const override { return {-kInf, kInf}; }

 private:
  std::function<double(double, double)> opposing_;
  double bound_;
};

std::optional<double> EdgeTime(const CurrentField& field, double length, double t0,
                               double tolerance = 1e-5, double max_time = kInf) {
  FieldProbe probe(field);
  EdgeCost cost({.speed = kSpeed, .relative_tolerance = tolerance}, probe);
  return cost.TravelTime(Vec2(0, 0), Vec2(length, 0), t0, max_time);
}

// A tidal current against the vehicle, 0.305 to 0.495 m/s at V = 0.5: the ground speed swings
// between 1 % and 39 % of V, so the whole edge is crept in time. Distance over ground is then
// d(T) = (V - u0) T - (u1 / omega) (sin(omega (t0 + T)) - sin(omega t0)), solved for d = L.
TEST(EdgeCostCreepTest, TidalCreepMatchesTheClosedForm) {
  const double u0 = 0.4;
  const double u1 = 0.095;
  const double omega = 2.0 * std::numbers::pi / 12.42;
  const OpposingCurrent tide([&](double, double t) { return u0 + u1 * std::cos(omega * t); },
                             u0 + u1);
  const double length = 2.0;
  for (const double t0 : {0.0, 3.1, 7.7}) {
    const auto distance = [&](double time) {
      return (kSpeed - u0) * time -
             u1 / omega * (std::sin(omega * (t0 + time)) - std::sin(omega * t0)) - length;
    };
    std::uintmax_t iterations = 200;
    const auto [lo, hi] = boost::math::tools::toms748_solve(
        distance, 0.0, 100.0, boost::math::tools::eps_tolerance<double>(50), iterations);
    const double exact = 0.5 * (lo + hi);
    ASSERT_GT(exact, 12.42);  // at least one full tidal cycle on the edge
    FieldProbe probe(tide);
    EdgeCost cost({.speed = kSpeed}, probe);
    const std::optional<double> time = cost.TravelTime(Vec2(0, 0), Vec2(length, 0), t0);
    ASSERT_TRUE(time.has_value()) << "t0=" << t0;
    // Stepping in time: 205 current model calls at t0 = 0, where steps in distance took 1273.
    EXPECT_LT(probe.calls(), 400U) << "t0=" << t0;
    EXPECT_NEAR(*time / exact, 1.0, 1e-5) << "t0=" << t0;
    const std::optional<double> tight = EdgeTime(tide, length, t0, 1e-9);
    ASSERT_TRUE(tight.has_value());
    EXPECT_NEAR(*tight / exact, 1.0, 1e-8) << "t0=" << t0;
  }
}

// A steady bump of opposing current that leaves 2 % of V over ground at its crest: the edge is
// integrated in distance up to the bump, in time across it, and in distance again after it.
// T = integral of dx / (V - u(x)), by Gauss-Kronrod quadrature.
TEST(EdgeCostCreepTest, SlowPatchMidwayMatchesQuadrature) {
  const auto opposing = [](double x, double) { return 0.49 * std::exp(-(x - 5.0) * (x - 5.0)); };
  const OpposingCurrent bump(opposing, 0.49);
  const double exact = boost::math::quadrature::gauss_kronrod<double, 61>::integrate(
      [&](double x) { return 1.0 / (kSpeed - opposing(x, 0.0)); }, 0.0, 10.0, 15, 1e-14);
  const std::optional<double> time = EdgeTime(bump, 10.0, 0.0);
  ASSERT_TRUE(time.has_value());
  EXPECT_NEAR(*time / exact, 1.0, 1e-5);
  const std::optional<double> tight = EdgeTime(bump, 10.0, 0.0, 1e-9);
  ASSERT_TRUE(tight.has_value());
  EXPECT_NEAR(*tight / exact, 1.0, 1e-8);
}

// Where the opposing current rises to V at one point, the ground speed 0.1 |x - 5| falls to zero
// there and the time to reach it diverges (T(x) = 10 ln(5 / (5 - x)) for x < 5): the edge can
// never be flown. With a time limit it ends late after a bounded number of current model calls:
// 745 here, where steps in distance shrank toward the pole for 1677.
TEST(EdgeCostCreepTest, StallEndsLateWithBoundedWork) {
  const OpposingCurrent wall([](double x, double) { return kSpeed - 0.1 * std::abs(5.0 - x); },
                             kSpeed);
  FieldProbe probe(wall);
  EdgeCost cost({.speed = kSpeed}, probe);
  EXPECT_FALSE(cost.TravelTime(Vec2(0, 0), Vec2(8, 0), 0.0, 200.0).has_value());
  EXPECT_LT(probe.calls(), 1000U);
  // Short of the stall, the closed form.
  const std::optional<double> short_of_it = cost.TravelTime(Vec2(0, 0), Vec2(4.9, 0), 0.0);
  ASSERT_TRUE(short_of_it.has_value());
  EXPECT_NEAR(*short_of_it / (10.0 * std::log(5.0 / 0.1)), 1.0, 1e-5);
}

}  // namespace
}  // namespace zermelo::core
