// Built-in analytic current fields, in their own dimensionless frame.
//
// UniformCurrent and LinearShear have closed-form optimal paths and exist for tests; the
// meandering jet is the benchmark of DESIGN.md (a kinematic model of the Gulf Stream).
#pragma once

#include <limits>
#include <utility>

#include "core/field/current_field.h"

namespace zermelo::core {

// Velocity w everywhere, at all times.
class UniformCurrent final : public CurrentField {
 public:
  UniformCurrent(Vec2 velocity, Box domain)
      : velocity_(std::move(velocity)), domain_(std::move(domain)) {}

  Vec2 Velocity(const Vec2& /*p*/, double /*depth_m*/, double /*t*/) const override {
    return velocity_;
  }
  CurrentSample VelocityAndGradient(const Vec2& /*p*/, double /*depth_m*/,
                                    double /*t*/) const override {
    return {velocity_, {}};
  }
  double SpeedBound(const Box& /*area*/, const TimeWindow& /*window*/) const override {
    return velocity_.norm();
  }
  Box Domain() const override { return domain_; }
  TimeWindow Span() const override;

 private:
  Vec2 velocity_;
  Box domain_;
};

// u = u0 + shear * y, v = 0: a steady shear flow (Zermelo's textbook case).
class LinearShear final : public CurrentField {
 public:
  LinearShear(double u0, double shear, Box domain)
      : u0_(u0), shear_(shear), domain_(std::move(domain)) {}

  Vec2 Velocity(const Vec2& p, double /*depth_m*/, double /*t*/) const override {
    return {u0_ + shear_ * p.y(), 0.0};
  }
  CurrentSample VelocityAndGradient(const Vec2& p, double depth_m, double t) const override;
  double SpeedBound(const Box& area, const TimeWindow& window) const override;
  Box Domain() const override { return domain_; }
  TimeWindow Span() const override;

 private:
  double u0_;
  double shear_;
  Box domain_;
};

// The meandering jet of DESIGN.md:
//   phi = 1 - tanh((y - B(t) cos(k(x - c t))) / sqrt(1 + k^2 B(t)^2 sin^2(k(x - c t)))),
//   B(t) = B0 + eps cos(omega t + theta), u = -dphi/dy, v = dphi/dx,
// with analytic first derivatives. Domain x in [0, 10], y in [-4, 4], unbounded in time.
class MeanderingJet final : public CurrentField {
 public:
  struct Parameters {
    double b0 = 1.2;
    double epsilon = 0.3;
    double omega = 0.4;
    double theta = 1.5707963267948966;  // pi / 2
    double k = 0.84;
    double c = 0.12;
  };

  MeanderingJet();
  explicit MeanderingJet(const Parameters& parameters);

  Vec2 Velocity(const Vec2& p, double depth_m, double t) const override;
  CurrentSample VelocityAndGradient(const Vec2& p, double depth_m, double t) const override;
  // The jet is periodic in x - ct and in t, so one global bound serves every area and window.
  double SpeedBound(const Box& /*area*/, const TimeWindow& /*window*/) const override {
    return speed_bound_;
  }
  Box Domain() const override { return kDomain; }
  TimeWindow Span() const override;

  const Parameters& parameters() const { return parameters_; }

  // The benchmark's domain, for fields that share it.
  static inline const Box kDomain{Vec2(0.0, -4.0), Vec2(10.0, 4.0)};

 private:
  double ComputeSpeedBound() const;

  Parameters parameters_;
  double speed_bound_;
};

}  // namespace zermelo::core
