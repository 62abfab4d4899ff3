// CurrentField: the ocean current as the planner sees it.
//
// Contract: velocity (u east, v north) at a position in the field's planar frame (metres in the
// local frame for forecasts, dimensionless for analytic fields), a depth in metres (positive down)
// and a time (seconds since the Unix epoch, or dimensionless). Implementations are immutable after
// construction, so every method may be called from many threads at once. Counting calls (CMC) is
// the job of FieldProbe, which each search owns, so that no shared counter is written.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/common/vec2.h"

namespace zermelo::core {

// Spatial derivatives of the velocity, used by Zermelo's heading equation.
struct VelocityGradient {
  double u_x = 0.0;
  double u_y = 0.0;
  double v_x = 0.0;
  double v_y = 0.0;
};

struct CurrentSample {
  Vec2 velocity = Vec2::Zero();
  VelocityGradient gradient;
};

class CurrentField {
 public:
  virtual ~CurrentField() = default;

  virtual Vec2 Velocity(const Vec2& p, double depth_m, double t) const = 0;
  // Velocity and its spatial gradient from the same interpolant as Velocity().
  virtual CurrentSample VelocityAndGradient(const Vec2& p, double depth_m, double t) const = 0;
  // An upper bound on the current speed over `area` during `window`, at every depth. A* relies
  // on it never being below the true maximum.
  virtual double SpeedBound(const Box& area, const TimeWindow& window) const = 0;
  // Where and when the field has data. Analytic fields may be unbounded in time.
  virtual Box Domain() const = 0;
  virtual TimeWindow Span() const = 0;
  // The times, ascending, where the field's dependence on time is not smooth: the forecast's time
  // steps under linear or Hermite interpolation (a kink or a jump of a higher derivative), the
  // midpoints between them under nearest (a jump). Between two breaks the field is smooth in t,
  // which is what a Runge-Kutta step needs to reach its order; EdgeCost ends steps on them.
  // Empty for a field smooth in time (the analytic ones). Valid as long as the field lives.
  virtual std::span<const double> TimeBreaks() const { return {}; }
  // The fractions in (0, 1), ascending, of the straight line a -> b where the field's dependence
  // on position is not smooth (a gridded field's cell boundaries), written to `fractions` (which
  // is cleared first). Nothing for a field smooth in space.
  virtual void SpaceBreaks(const Vec2& /*a*/, const Vec2& /*b*/,
                           std::vector<double>& fractions) const {
    fractions.clear();
  }
};

// A per-search view of a field that counts current model calls (CMC). Not thread-safe: each
// search, or each thread, owns its own probe over the shared field.
class FieldProbe {
 public:
  explicit FieldProbe(const CurrentField& field, double depth_m = 0.0)
      : field_(&field), depth_m_(depth_m) {}

  Vec2 Velocity(const Vec2& p, double t) {
    ++calls_;
    return field_->Velocity(p, depth_m_, t);
  }
  CurrentSample VelocityAndGradient(const Vec2& p, double t) {
    ++calls_;
    return field_->VelocityAndGradient(p, depth_m_, t);
  }
  const CurrentField& field() const { return *field_; }
  std::span<const double> TimeBreaks() const { return field_->TimeBreaks(); }
  void SpaceBreaks(const Vec2& a, const Vec2& b, std::vector<double>& fractions) const {
    field_->SpaceBreaks(a, b, fractions);
  }
  std::uint64_t calls() const { return calls_; }

 private:
  const CurrentField* field_;
  double depth_m_;
  std::uint64_t calls_ = 0;
};

}  // namespace zermelo::core
