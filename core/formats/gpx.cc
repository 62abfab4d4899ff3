#include "core/formats/gpx.h"

#include <cstddef>
#include <sstream>

#include "core/common/format.h"
#include "core/common/status_macros.h"
#include "core/common/utc_time.h"
#include "core/formats/export_text.h"
#include "core/plan/plan_check.h"

namespace zermelo::core {

Result<std::string> WriteGpx(const Plan& plan) {
  RETURN_IF_ERROR(CheckExportablePlan(plan, "GPX"));
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<gpx version=\"1.1\" creator=\"Zermelo\" xmlns=\"http://www.topografix.com/GPX/1/1\">\n";
  const std::string name = XmlEscape("Zermelo plan over " + plan.field);
  std::string description = "Speed " + FormatNumber(plan.speed) +
                            " m/s through the water. Depart " + FormatRfc3339(plan.depart_time) +
                            ", arrive " + FormatRfc3339(plan.arrival_time()) + ", travel time " +
                            FormatFixed(plan.travel_time / 3600.0, 2) + " h.";
  for (const std::string& warning : plan.warnings) description += " Warning: " + warning;
  out << "  <metadata>\n    <name>" << name << "</name>\n    <desc>" << XmlEscape(description)
      << "</desc>\n  </metadata>\n";
  out << "  <rte>\n    <name>" << name << "</name>\n";
  for (std::size_t k = 0; k < plan.waypoints.size(); ++k) {
    const PlanWaypoint& w = plan.waypoints[k];
    const double lon_deg = w.lon_lat.lon_deg == 180.0 ? -180.0 : w.lon_lat.lon_deg;
    std::string about = k == 0 ? "start" : (w.is_goal ? "goal" : "waypoint");
    if (k > 0) {
      const PlanLeg& leg = plan.legs[k - 1];
      about += "; leg " + FormatFixed(leg.duration / 3600.0, 2) + " h, heading " +
               FormatFixed(leg.heading_deg, 1) + " deg, course " + FormatFixed(leg.course_deg, 1) +
               " deg";
    }
    // wptType's order: time before name before desc.
    out << "    <rtept lat=\"" << FormatFixed(w.lon_lat.lat_deg, 7) << "\" lon=\""
        << FormatFixed(lon_deg, 7) << "\">\n"
        << "      <time>" << FormatRfc3339(w.time) << "</time>\n"
        << "      <name>" << WaypointName(k) << "</name>\n"
        << "      <desc>" << XmlEscape(about) << "</desc>\n"
        << "    </rtept>\n";
  }
  out << "  </rte>\n</gpx>\n";
  return out.str();
}

}  // namespace zermelo::core
