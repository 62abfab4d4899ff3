#include "core/plan/plan_check.h"

#include <cmath>
#include <cstddef>
#include <string>

#include "core/common/format.h"

namespace zermelo::core {

Status CheckExportablePlan(const Plan& plan, std::string_view writer) {
  const std::string who = std::string(writer) + " writer: ";
  if (!plan.geographic) {
    return InvalidArgument(who +
                           "plan.geographic: needs a geographic plan (lon/lat, Unix times), " +
                           "but the plan over '" + plan.field + "' is in the field's own x, y");
  }
  const std::size_t n = plan.waypoints.size();
  if (n < 2) {
    return InvalidArgument(who +
                           "plan.waypoints: must have at least 2, the start and a goal (got " +
                           std::to_string(n) + ")");
  }
  if (plan.legs.size() != n - 1) {
    return InvalidArgument(who + "plan.legs: must be one fewer than the " + std::to_string(n) +
                           " waypoints (got " + std::to_string(plan.legs.size()) + ")");
  }
  if (!std::isfinite(plan.depart_time) || !std::isfinite(plan.travel_time)) {
    return InvalidArgument(who + "plan.depart_time, plan.travel_time: must be finite");
  }
  for (std::size_t k = 0; k < n; ++k) {
    const PlanWaypoint& w = plan.waypoints[k];
    const std::string name = "plan.waypoints[" + std::to_string(k) + "]";
    if (!(std::fabs(w.lon_lat.lon_deg) <= 180.0) || !(std::fabs(w.lon_lat.lat_deg) <= 90.0)) {
      return InvalidArgument(who + name + ": lon/lat must be within +-180 / +-90 degrees (got " +
                             FormatNumber(w.lon_lat.lon_deg) + ", " +
                             FormatNumber(w.lon_lat.lat_deg) + ")");
    }
    if (!std::isfinite(w.time)) return InvalidArgument(who + name + ".time: must be finite");
  }
  return OkStatus();
}

}  // namespace zermelo::core
