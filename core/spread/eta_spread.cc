#include "core/spread/eta_spread.h"

#include <cmath>
#include <limits>
#include <string>

#include "core/common/format.h"
#include "core/common/status_macros.h"
#include "core/spread/homing.h"
#include "core/spread/member_errors.h"
#include "core/spread/perturbed_field.h"

namespace zermelo::core {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// One member's arrival at route.back(), or +inf when it cannot fly the route.
// Each leg is held as planned (EdgeCost, so a member with no error is the plan exactly); when it
// cannot be held the member homes on the leg's waypoint from the leg's start (the same line-holding
// heading while it can hold the line, core/spread/homing.h) and flies on from where it is captured.
double FlyMember(const std::vector<Vec2>& route, double depart_time, double time_cap,
                 double capture_radius, const FlightContext& context, const MemberErrors& errors) {
  const double speed = context.cost.speed * errors.speed_factor;
  if (!(speed > 0.0)) return kInf;  // a normal speed error below -100 %
  const PerturbedField field(*context.field, errors);
  FlightContext member = context;
  member.field = &field;
  member.cost.speed = speed;
  LegFlyer flyer(member);
  const HomingProblem homing{&field, context.obstacles, speed, context.depth_m, capture_radius};
  double t = depart_time;
  Vec2 at = route[0];
  for (std::size_t i = 0; i + 1 < route.size(); ++i) {
    const double left = time_cap - (t - depart_time);
    if (const std::optional<double> leg = flyer.FlyLeg(at, route[i + 1], t, left)) {
      t += *leg;
      at = route[i + 1];
      continue;
    }
    const HomingResult homed = Home(homing, at, route[i + 1], t, left);
    if (homed.outcome != HomingOutcome::kCaptured) return kInf;
    t = homed.time;
    at = homed.position;
  }
  return t;
}

}  // namespace

Status EtaSpreadOptions::Validate() const {
  if (members < 1) {
    return InvalidArgument("members: must be at least 1 (got " + std::to_string(members) + ")");
  }
  if (!std::isfinite(time_cap_factor) || !(time_cap_factor > 1.0)) {
    return InvalidArgument("time_cap_factor: must be finite and > 1 (got " +
                           FormatNumber(time_cap_factor) + ")");
  }
  if (!std::isfinite(capture_radius) || !(capture_radius > 0.0)) {
    return InvalidArgument("capture_radius: must be finite and > 0 (got " +
                           FormatNumber(capture_radius) + ")");
  }
  return model.Validate();
}

Result<EtaSpread> FlyEtaSpread(const std::vector<Vec2>& route, double depart_time,
                               double plan_arrival, const FlightContext& context,
                               const EtaSpreadOptions& options, ThreadPool* pool,
                               const StopCondition& stop) {
  RETURN_IF_ERROR(options.Validate());
  RETURN_IF_ERROR(ValidateFlightContext(context));
  if (route.size() < 2) {
    return InvalidArgument("route: needs at least 2 points (got " + std::to_string(route.size()) +
                           ")");
  }
  if (!std::isfinite(depart_time) || !std::isfinite(plan_arrival) ||
      !(plan_arrival > depart_time)) {
    return InvalidArgument("plan_arrival: must be finite and after depart_time (got " +
                           FormatNumber(plan_arrival) + " and " + FormatNumber(depart_time) + ")");
  }
  EtaSpread out;
  out.members = options.members;
  out.seed = options.seed;
  out.depart_time = depart_time;
  out.plan_arrival = plan_arrival;
  out.member_arrivals.assign(static_cast<std::size_t>(options.members),
                             std::numeric_limits<double>::quiet_NaN());
  const double time_cap = options.time_cap_factor * (plan_arrival - depart_time);
  // Each index writes its own slot: no lock, and the same slots whatever thread flies them.
  ParallelFor(options.members, pool, [&](int i) {
    if (stop.ShouldStop()) return false;
    const MemberErrors errors = DrawMemberErrors(options.model, options.seed, i);
    out.member_arrivals[static_cast<std::size_t>(i)] =
        FlyMember(route, depart_time, time_cap, options.capture_radius, context, errors);
    return true;
  });
  std::vector<double> finished;
  finished.reserve(out.member_arrivals.size());
  for (const double t : out.member_arrivals) {
    if (!std::isnan(t)) finished.push_back(t);
  }
  out.finished = static_cast<int>(finished.size());
  out.arrival = SummarizeArrivals(finished);
  if (out.finished < out.members) out.termination = StopTermination(stop);
  return out;
}

}  // namespace zermelo::core
