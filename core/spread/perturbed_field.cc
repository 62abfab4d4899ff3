#include "core/spread/perturbed_field.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace zermelo::core {

PerturbedField::PerturbedField(const CurrentField& forecast, MemberErrors errors)
    : forecast_(&forecast),
      errors_(std::move(errors)),
      span_(forecast.Span()),
      cos_(errors_.current_scale * std::cos(errors_.rotation_rad)),
      sin_(errors_.current_scale * std::sin(errors_.rotation_rad)) {
  const std::span<const double> breaks = forecast.TimeBreaks();
  breaks_.reserve(breaks.size());
  for (const double b : breaks) breaks_.push_back(b - errors_.time_offset);
}

double PerturbedField::ForecastTime(double t) const {
  return std::clamp(t + errors_.time_offset, span_.begin, span_.end);
}

Vec2 PerturbedField::Velocity(const Vec2& p, double depth_m, double t) const {
  Vec2 w = Turn(forecast_->Velocity(p, depth_m, ForecastTime(t)));
  if (!errors_.perturbation.empty()) w += errors_.perturbation.Velocity(p, t);
  return w;
}

CurrentSample PerturbedField::VelocityAndGradient(const Vec2& p, double depth_m, double t) const {
  const CurrentSample base = forecast_->VelocityAndGradient(p, depth_m, ForecastTime(t));
  CurrentSample out;
  out.velocity = Turn(base.velocity);
  // The gradient turns like the velocity: d(R w) / dx_j = R dw / dx_j.
  const Vec2 dx = Turn({base.gradient.u_x, base.gradient.v_x});
  const Vec2 dy = Turn({base.gradient.u_y, base.gradient.v_y});
  out.gradient = {dx.x(), dy.x(), dx.y(), dy.y()};
  if (!errors_.perturbation.empty()) {
    const CurrentSample w = errors_.perturbation.VelocityAndGradient(p, t);
    out.velocity += w.velocity;
    out.gradient.u_x += w.gradient.u_x;
    out.gradient.u_y += w.gradient.u_y;
    out.gradient.v_x += w.gradient.v_x;
    out.gradient.v_y += w.gradient.v_y;
  }
  return out;
}

double PerturbedField::SpeedBound(const Box& area, const TimeWindow& window) const {
  // The window in the forecast's clock, clamped as ForecastTime clamps.
  const TimeWindow shifted{std::clamp(window.begin + errors_.time_offset, span_.begin, span_.end),
                           std::clamp(window.end + errors_.time_offset, span_.begin, span_.end)};
  return errors_.current_scale * forecast_->SpeedBound(area, shifted) +
         errors_.perturbation.SpeedBound();
}

}  // namespace zermelo::core
