#include "core/spread/homing.h"

#include <algorithm>
#include <cmath>

namespace zermelo::core {
namespace {

// Step lengths (ground distance per step) are at most this fraction of the distance to the
// waypoint when homing starts, and at most half the distance still to go (at least half the
// capture radius): RK4 steps of ~1 % of a leg stay far below the scales a forecast resolves
// (its grid cells, the error model's decorrelation length), refine toward the waypoint so the
// capture is found to a small fraction of the radius, and still number only hundreds per leg.
constexpr double kMaxStepFraction = 0.01;

// The largest crab off the waypoint's bearing, sin(60 degrees): beyond it the glider makes less
// than half its speed toward the waypoint. The limit keeps the steering continuous in the current
// (a law that switches from holding, nearly across the line, to straight at the waypoint jumps, and
// an integration of a jump slides on it with a result that depends on the step).
constexpr double kMaxCrabSin = 0.8660254037844386;

// Where on the segment a -> b (at fraction f in [0, 1]) it first comes within r of c, or -1.
double FirstWithin(const Vec2& a, const Vec2& b, const Vec2& c, double r) {
  const Vec2 d = b - a;
  const Vec2 m = a - c;
  const double dd = d.squaredNorm();
  const double mm = m.squaredNorm() - r * r;
  if (mm <= 0.0) return 0.0;
  if (dd == 0.0) return -1.0;
  const double md = m.dot(d);
  const double disc = md * md - dd * mm;
  if (disc < 0.0) return -1.0;
  const double f = (-md - std::sqrt(disc)) / dd;
  return f >= 0.0 && f <= 1.0 ? f : -1.0;
}

}  // namespace

std::string_view HomingOutcomeName(HomingOutcome outcome) {
  switch (outcome) {
    case HomingOutcome::kCaptured:
      return "captured";
    case HomingOutcome::kTimeCap:
      return "time cap";
    case HomingOutcome::kLeftDomain:
      return "left the domain";
    case HomingOutcome::kLeftSpan:
      return "left the span";
    case HomingOutcome::kBlocked:
      return "blocked";
  }
  return "unknown";
}

Vec2 HomingHeading(const Vec2& p, const Vec2& waypoint, const Vec2& w, double speed) {
  const Vec2 r = waypoint - p;
  const double dist = r.norm();
  if (dist == 0.0) return Vec2::Zero();
  const Vec2 e = r / dist;
  const Vec2 n(-e.y(), e.x());
  // The crab that cancels the current across the line, limited to kMaxCrabSin.
  const double s = std::clamp(w.dot(n) / speed, -kMaxCrabSin, kMaxCrabSin);
  return speed * (std::sqrt(1.0 - s * s) * e - s * n);
}

HomingResult Home(const HomingProblem& problem, const Vec2& from, const Vec2& waypoint, double t0,
                  double max_time) {
  const CurrentField& field = *problem.field;
  const Box domain = field.Domain();
  const TimeWindow span = field.Span();
  const double radius = problem.capture_radius;
  auto ground = [&](const Vec2& p, double t) {
    const Vec2 w = field.Velocity(p, problem.depth_m, t);
    return Vec2(HomingHeading(p, waypoint, w, problem.speed) + w);
  };
  Vec2 p = from;
  double t = t0;
  if ((waypoint - p).norm() <= radius) return {HomingOutcome::kCaptured, p, t};
  const double max_step = std::max(kMaxStepFraction * (waypoint - p).norm(), 0.5 * radius);
  while (true) {
    if (t - t0 > max_time) return {HomingOutcome::kTimeCap, p, t};
    if (!domain.Contains(p)) return {HomingOutcome::kLeftDomain, p, t};
    if (t > span.end) return {HomingOutcome::kLeftSpan, p, t};
    const double dist = (waypoint - p).norm();
    const double step = std::min(max_step, std::max(0.5 * dist, 0.5 * radius));
    // The ground speed is at most speed + |w|: a step of this time moves at most `step`.
    const double w0 = field.Velocity(p, problem.depth_m, t).norm();
    const double dt = step / (problem.speed + w0);
    const Vec2 k1 = ground(p, t);
    const Vec2 k2 = ground(p + 0.5 * dt * k1, t + 0.5 * dt);
    const Vec2 k3 = ground(p + 0.5 * dt * k2, t + 0.5 * dt);
    const Vec2 k4 = ground(p + dt * k3, t + dt);
    const Vec2 q = p + (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    if (problem.obstacles != nullptr && problem.obstacles->SegmentBlocked(p, q)) {
      return {HomingOutcome::kBlocked, p, t};
    }
    // Captured within the step: the time at the first point of the step's chord inside the disc.
    const double f = FirstWithin(p, q, waypoint, radius);
    if (f >= 0.0) {
      const Vec2 at = p + f * (q - p);
      const double t_at = t + f * dt;
      if (t_at - t0 > max_time) return {HomingOutcome::kTimeCap, at, t_at};
      if (t_at > span.end) return {HomingOutcome::kLeftSpan, at, t_at};
      return {HomingOutcome::kCaptured, at, t_at};
    }
    p = q;
    t += dt;
  }
}

}  // namespace zermelo::core
