#include "core/formats/csv.h"

#include <cstddef>
#include <sstream>

#include "core/common/format.h"
#include "core/common/status_macros.h"
#include "core/common/utc_time.h"
#include "core/formats/export_text.h"
#include "core/formats/webb_ddmm.h"
#include "core/plan/plan_check.h"

namespace zermelo::core {

Result<std::string> WriteCsv(const Plan& plan) {
  RETURN_IF_ERROR(CheckExportablePlan(plan, "CSV"));
  std::ostringstream out;
  out << "index,lon_deg,lat_deg,lon_ddmm,lat_ddmm,time,is_goal,leg_duration_s,leg_distance_m,"
         "heading_deg,course_deg,current_east_mps,current_north_mps\n";
  for (std::size_t k = 0; k < plan.waypoints.size(); ++k) {
    const PlanWaypoint& w = plan.waypoints[k];
    out << k << ',' << FormatFixed(w.lon_lat.lon_deg, 7) << ',' << FormatFixed(w.lon_lat.lat_deg, 7)
        << ',' << FormatWebbDdmm(w.lon_lat.lon_deg, WebbAxis::kLongitude) << ','
        << FormatWebbDdmm(w.lon_lat.lat_deg, WebbAxis::kLatitude) << ',' << FormatRfc3339(w.time)
        << ',' << (w.is_goal ? 1 : 0) << ',';
    if (k == 0) {
      out << ",,,,,\n";
      continue;
    }
    const PlanLeg& leg = plan.legs[k - 1];
    out << FormatFixed(leg.duration, 3) << ',' << FormatFixed(leg.distance, 1) << ','
        << FormatFixed(leg.heading_deg, 3) << ',' << FormatFixed(leg.course_deg, 3) << ','
        << FormatFixed(leg.mean_current.x(), 4) << ',' << FormatFixed(leg.mean_current.y(), 4)
        << '\n';
  }
  return out.str();
}

}  // namespace zermelo::core
