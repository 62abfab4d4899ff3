// The ocean one Monte Carlo member flies through: the forecast scaled, rotated and shifted in
// time, plus a smooth random perturbation (core/spread/error_model.h):
//   w(x, t) = c R(theta) w_forecast(x, clamp(t + dt)) + w'(x, t),
// where clamp holds the forecast's first or last time outside its span. Domain() and Span() are
// the forecast's (a member leaves the forecast where the plan would), TimeBreaks() are the
// forecast's shifted by -dt (where its interpolation kinks in the member's clock). Immutable;
// thread-safe like the field it wraps, which must outlive it.
#pragma once

#include <span>
#include <vector>

#include "core/field/current_field.h"
#include "core/spread/member_errors.h"

namespace zermelo::core {

class PerturbedField final : public CurrentField {
 public:
  PerturbedField(const CurrentField& forecast, MemberErrors errors);

  Vec2 Velocity(const Vec2& p, double depth_m, double t) const override;
  CurrentSample VelocityAndGradient(const Vec2& p, double depth_m, double t) const override;
  double SpeedBound(const Box& area, const TimeWindow& window) const override;
  Box Domain() const override { return forecast_->Domain(); }
  TimeWindow Span() const override { return span_; }
  std::span<const double> TimeBreaks() const override { return breaks_; }
  void SpaceBreaks(const Vec2& a, const Vec2& b, std::vector<double>& fractions) const override {
    forecast_->SpaceBreaks(a, b, fractions);
  }

 private:
  double ForecastTime(double t) const;
  Vec2 Turn(const Vec2& w) const {
    return {cos_ * w.x() - sin_ * w.y(), sin_ * w.x() + cos_ * w.y()};
  }

  const CurrentField* forecast_;
  MemberErrors errors_;
  TimeWindow span_;
  double cos_;  // c cos(theta)
  double sin_;  // c sin(theta)
  std::vector<double> breaks_;
};

}  // namespace zermelo::core
