#include "core/formats/seaglider_targets.h"

#include <cmath>
#include <cstddef>
#include <sstream>

#include "core/common/format.h"
#include "core/common/status_macros.h"
#include "core/common/utc_time.h"
#include "core/formats/export_text.h"
#include "core/formats/webb_ddmm.h"
#include "core/plan/plan_check.h"

namespace zermelo::core {

Status SeagliderTargetsOptions::Validate() const {
  if (!(radius_m > 0.0) || !std::isfinite(radius_m)) {
    return InvalidArgument("radius_m: must be positive and finite (got " + FormatNumber(radius_m) +
                           ")");
  }
  return OkStatus();
}

Result<std::string> WriteSeagliderTargets(const Plan& plan,
                                          const SeagliderTargetsOptions& options) {
  RETURN_IF_ERROR(options.Validate());
  RETURN_IF_ERROR(CheckExportablePlan(plan, "Seaglider targets"));
  const std::size_t n = plan.waypoints.size();
  std::ostringstream out;
  out << "/ Seaglider targets written by Zermelo: time-optimal plan over '" << OneLine(plan.field)
      << "' at " << FormatNumber(plan.speed) << " m/s through the water\n";
  const LonLat& start = plan.waypoints.front().lon_lat;
  out << "/ Depart " << FormatRfc3339(plan.depart_time) << " from lon "
      << FormatFixed(start.lon_deg, 6) << ", lat " << FormatFixed(start.lat_deg, 6) << " ("
      << WaypointName(0) << ", not a target)\n";
  for (std::size_t k = 1; k < n; ++k) {
    out << "/ " << WaypointName(k) << " ETA " << FormatRfc3339(plan.waypoints[k].time)
        << (plan.waypoints[k].is_goal ? " goal" : "") << "\n";
  }
  for (const std::string& warning : plan.warnings) {
    out << "/ Plan warning: " << OneLine(warning) << "\n";
  }
  out << "/ NAME lat=DDMM.MMMM lon=DDDMM.MMMM radius=M goto=NEXT\n";
  for (std::size_t k = 1; k < n; ++k) {
    const LonLat& p = plan.waypoints[k].lon_lat;
    out << WaypointName(k) << " lat=" << FormatWebbDdmm(p.lat_deg, WebbAxis::kLatitude)
        << " lon=" << FormatWebbDdmm(p.lon_deg, WebbAxis::kLongitude)
        << " radius=" << FormatNumber(options.radius_m)
        << " goto=" << WaypointName(k + 1 < n ? k + 1 : k) << "\n";
  }
  return out.str();
}

}  // namespace zermelo::core
