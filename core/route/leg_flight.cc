#include "core/route/leg_flight.h"

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include <boost/numeric/odeint/integrate/integrate_adaptive.hpp>
#include <boost/numeric/odeint/stepper/generation.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>

#include "core/common/format.h"

namespace zermelo::core {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Clockwise from +y (north), in [0, 360); 0 for a zero vector.
double CompassDeg(const Vec2& v) {
  if (v.x() == 0.0 && v.y() == 0.0) return 0.0;
  double deg = std::atan2(v.x(), v.y()) * 180.0 / std::numbers::pi;
  if (deg < 0.0) deg += 360.0;
  return deg >= 360.0 ? 0.0 : deg;
}

std::string Point(const Vec2& p) {
  return "(" + FormatNumber(p.x()) + ", " + FormatNumber(p.y()) + ")";
}

// The integral of the current over time along the leg a -> b leaving at t0, and the time it took:
// d/ds (t, W) = (1, w) / s_ground. Its own Dormand-Prince integration, tighter than EdgeCost's, so
// the mean is good to well below the leg time's own error. nullopt where the line cannot be held.
struct CurrentIntegral {
  Vec2 integral = Vec2::Zero();
  double duration = 0.0;
};
std::optional<CurrentIntegral> IntegrateCurrent(const FlightContext& context, const Vec2& a,
                                                const Vec2& b, double t0) {
  using State = std::array<double, 3>;  // t, integral of u dt, integral of v dt
  const Vec2 delta = b - a;
  const double length = delta.norm();
  const Vec2 e = delta / length;
  bool feasible = true;
  const auto rhs = [&](const State& x, State& dxds, double s) {
    const Vec2 w = context.field->Velocity(a + s * e, context.depth_m, x[0]);
    const std::optional<double> ground = GroundSpeed(e, w, context.cost.speed);
    if (!ground) feasible = false;
    const double pace = ground ? 1.0 / *ground : 0.0;
    dxds = {pace, w.x() * pace, w.y() * pace};
  };
  namespace odeint = boost::numeric::odeint;
  const double tolerance = std::min(1e-10, 1e-3 * context.cost.relative_tolerance);
  auto stepper = odeint::make_controlled(tolerance, tolerance, odeint::runge_kutta_dopri5<State>());
  State state{t0, 0.0, 0.0};
  odeint::integrate_adaptive(stepper, rhs, state, 0.0, length, length / 16.0);
  if (!feasible) return std::nullopt;
  return CurrentIntegral{Vec2(state[1], state[2]), state[0] - t0};
}

// The mean of the current at evenly spaced points of the leg, each taken when a glider at
// constant ground speed would pass it.
Vec2 SampledMeanCurrent(const FlightContext& context, const Vec2& a, const Vec2& b, double t0,
                        double duration) {
  constexpr int kSamples = 32;
  Vec2 sum = Vec2::Zero();
  for (int k = 0; k < kSamples; ++k) {
    const double f = (k + 0.5) / kSamples;
    sum += context.field->Velocity(a + f * (b - a), context.depth_m, t0 + f * duration);
  }
  return sum / kSamples;
}

}  // namespace

Status ValidateFlightContext(const FlightContext& context) {
  if (context.field == nullptr) return InvalidArgument("field: must be set (got null)");
  if (Status status = context.cost.Validate(); !status.ok()) return status;
  if (!(context.depth_m >= 0.0) || !std::isfinite(context.depth_m)) {
    return InvalidArgument("depth_m: must be finite and >= 0 (got " +
                           FormatNumber(context.depth_m) + ")");
  }
  return OkStatus();
}

LegFlyer::LegFlyer(const FlightContext& context)
    : context_(context),
      domain_(context.field->Domain()),
      time_end_(context.field->Span().end),
      probe_(*context.field, context.depth_m),
      cost_(context.cost, probe_) {}

std::optional<double> LegFlyer::FlyLeg(const Vec2& a, const Vec2& b, double t0, double max_time) {
  if (!domain_.Contains(a) || !domain_.Contains(b)) return std::nullopt;
  if (context_.obstacles != nullptr && context_.obstacles->SegmentBlocked(a, b)) {
    return std::nullopt;
  }
  const double limit = std::min(max_time, time_end_ - t0);
  if (!(limit >= 0.0)) return std::nullopt;
  const std::optional<double> time = cost_.TravelTime(a, b, t0, limit);
  if (!time || t0 + *time > time_end_) return std::nullopt;
  return time;
}

std::optional<std::vector<double>> LegFlyer::FlyFrom(const std::vector<Vec2>& points,
                                                     std::size_t first, double t_first) {
  if (first >= points.size()) return std::nullopt;
  std::vector<double> times{t_first};
  times.reserve(points.size() - first);
  for (std::size_t i = first; i + 1 < points.size(); ++i) {
    const std::optional<double> leg = FlyLeg(points[i], points[i + 1], times.back());
    if (!leg) return std::nullopt;
    times.push_back(times.back() + *leg);
  }
  return times;
}

double LegFlyer::ArrivalFrom(const std::vector<Vec2>& points, std::size_t first, double t_first) {
  double t = t_first;
  for (std::size_t i = first; i + 1 < points.size(); ++i) {
    const std::optional<double> leg = FlyLeg(points[i], points[i + 1], t);
    if (!leg) return kInf;
    t += *leg;
  }
  return t;
}

std::optional<std::vector<double>> FlyPolyline(const std::vector<Vec2>& points, double depart_time,
                                               const FlightContext& context) {
  if (points.empty() || context.field == nullptr) return std::nullopt;
  LegFlyer flyer(context);
  return flyer.FlyFrom(points, 0, depart_time);
}

Result<std::vector<PlanLeg>> DescribeLegs(const std::vector<Vec2>& points, double depart_time,
                                          const FlightContext& context) {
  if (Status status = ValidateFlightContext(context); !status.ok()) return status;
  if (points.size() < 2) {
    return InvalidArgument("points: need at least 2 (got " + std::to_string(points.size()) + ")");
  }
  if (!std::isfinite(depart_time)) return InvalidArgument("depart_time: must be finite");
  const Box domain = context.field->Domain();
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) {
      return InvalidArgument("points: point " + std::to_string(i) + " must be finite");
    }
    if (!domain.Contains(points[i])) {
      return OutOfRange("points: point " + std::to_string(i) + " " + Point(points[i]) +
                        " is outside the field's domain");
    }
  }
  FieldProbe probe(*context.field, context.depth_m);
  EdgeCost cost(context.cost, probe);
  const double time_end = context.field->Span().end;
  std::vector<PlanLeg> legs;
  legs.reserve(points.size() - 1);
  double t = depart_time;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const Vec2& a = points[i];
    const Vec2& b = points[i + 1];
    const std::string name =
        "points: leg " + std::to_string(i) + " " + Point(a) + " -> " + Point(b);
    if (context.obstacles != nullptr && context.obstacles->SegmentBlocked(a, b)) {
      return InvalidArgument(name + " touches an obstacle");
    }
    // The same EdgeCost call as LegFlyer::FlyLeg, so the durations are FlyPolyline's.
    const std::optional<double> duration = cost.TravelTime(a, b, t);
    if (!duration) return InvalidArgument(name + " cannot be held against the current");
    if (t + *duration > time_end) {
      return OutOfRange(name + " arrives after the end of the field's time span");
    }
    PlanLeg leg;
    leg.duration = *duration;
    leg.distance = (b - a).norm();
    leg.course_deg = CompassDeg(b - a);
    if (leg.distance == 0.0) {
      leg.mean_current = context.field->Velocity(a, context.depth_m, t);
      leg.heading_deg = CompassDeg(-leg.mean_current);
    } else {
      const std::optional<CurrentIntegral> current = IntegrateCurrent(context, a, b, t);
      // EdgeCost found the leg feasible at the points it samples; the tighter integration may
      // still step into a sliver where the line cannot be held. The leg is flown all the same
      // (its duration is EdgeCost's), so describe it by a plain mean of the current along it.
      leg.mean_current = current && current->duration > 0.0
                             ? Vec2(current->integral / current->duration)
                             : SampledMeanCurrent(context, a, b, t, *duration);
      leg.heading_deg = CompassDeg((b - a) / *duration - leg.mean_current);
    }
    legs.push_back(leg);
    t += *duration;
  }
  return legs;
}

}  // namespace zermelo::core
