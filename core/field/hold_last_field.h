// HoldLastField: a field whose last time step lasts for ever.
//
// Weeks-long glider missions often outlast a forecast. A pilot may choose to plan on by assuming
// the currents stay as the forecast's last step has them; this wrapper does exactly that and
// nothing else: before the end of the inner field's span it is the inner field, after it the
// inner field at the end. Span().end becomes +infinity, so a search no longer stops there. The
// wrapper shares ownership of the inner field. Immutable and thread-safe like every CurrentField.
#pragma once

#include <algorithm>
#include <limits>
#include <memory>
#include <span>
#include <utility>
#include <vector>

#include "core/field/current_field.h"

namespace zermelo::core {

class HoldLastField final : public CurrentField {
 public:
  explicit HoldLastField(std::shared_ptr<const CurrentField> inner)
      : inner_(std::move(inner)), held_from_(inner_->Span().end) {}

  Vec2 Velocity(const Vec2& p, double depth_m, double t) const override {
    return inner_->Velocity(p, depth_m, std::min(t, held_from_));
  }
  CurrentSample VelocityAndGradient(const Vec2& p, double depth_m, double t) const override {
    return inner_->VelocityAndGradient(p, depth_m, std::min(t, held_from_));
  }
  double SpeedBound(const Box& area, const TimeWindow& window) const override {
    return inner_->SpeedBound(
        area, {std::min(window.begin, held_from_), std::min(window.end, held_from_)});
  }
  Box Domain() const override { return inner_->Domain(); }
  TimeWindow Span() const override {
    return {inner_->Span().begin, std::numeric_limits<double>::infinity()};
  }
  // The inner field's breaks; its end, where holding starts, is one of them for a forecast.
  std::span<const double> TimeBreaks() const override { return inner_->TimeBreaks(); }
  void SpaceBreaks(const Vec2& a, const Vec2& b, std::vector<double>& fractions) const override {
    inner_->SpaceBreaks(a, b, fractions);
  }

  // The time from which the last step is held: the inner field's end.
  double held_from() const { return held_from_; }

 private:
  std::shared_ptr<const CurrentField> inner_;
  double held_from_;
};

}  // namespace zermelo::core
