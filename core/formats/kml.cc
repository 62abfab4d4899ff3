#include "core/formats/kml.h"

#include <cstddef>
#include <sstream>

#include "core/common/format.h"
#include "core/common/status_macros.h"
#include "core/common/utc_time.h"
#include "core/formats/export_text.h"
#include "core/plan/plan_check.h"

namespace zermelo::core {
namespace {

// 1e-7 degree is about 1 cm: finer than any forecast.
std::string Coordinates(const LonLat& p) {
  return FormatFixed(p.lon_deg, 7) + "," + FormatFixed(p.lat_deg, 7) + ",0";
}

}  // namespace

Result<std::string> WriteKml(const Plan& plan) {
  RETURN_IF_ERROR(CheckExportablePlan(plan, "KML"));
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n<Document>\n";
  out << "  <name>" << XmlEscape("Zermelo plan over " + plan.field) << "</name>\n";
  std::string description = "Speed " + FormatNumber(plan.speed) +
                            " m/s through the water. Depart " + FormatRfc3339(plan.depart_time) +
                            ", arrive " + FormatRfc3339(plan.arrival_time()) + ", travel time " +
                            FormatFixed(plan.travel_time / 3600.0, 2) + " h.";
  for (const std::string& warning : plan.warnings) description += "\nWarning: " + warning;
  out << "  <description>" << XmlEscape(description) << "</description>\n";

  out << "  <Placemark>\n    <name>Route</name>\n    <LineString>\n"
      << "      <tessellate>1</tessellate>\n      <coordinates>\n";
  for (const PlanWaypoint& w : plan.waypoints) out << "        " << Coordinates(w.lon_lat) << "\n";
  out << "      </coordinates>\n    </LineString>\n  </Placemark>\n";

  for (std::size_t k = 0; k < plan.waypoints.size(); ++k) {
    const PlanWaypoint& w = plan.waypoints[k];
    std::string name = WaypointName(k);
    if (k == 0) name += " (start)";
    if (w.is_goal) name += " (goal)";
    std::string about = k == 0 ? "Depart " + FormatRfc3339(w.time) : "ETA " + FormatRfc3339(w.time);
    if (k > 0) {
      const PlanLeg& leg = plan.legs[k - 1];
      about += ". Leg from " + WaypointName(k - 1) + ": " + FormatFixed(leg.duration / 3600.0, 2) +
               " h, " + FormatFixed(leg.distance / 1000.0, 2) + " km, heading " +
               FormatFixed(leg.heading_deg, 1) + " deg, course " + FormatFixed(leg.course_deg, 1) +
               " deg, mean current (" + FormatFixed(leg.mean_current.x(), 3) + ", " +
               FormatFixed(leg.mean_current.y(), 3) + ") m/s east, north";
    }
    out << "  <Placemark>\n    <name>" << XmlEscape(name) << "</name>\n"
        << "    <description>" << XmlEscape(about) << "</description>\n"
        << "    <TimeStamp><when>" << FormatRfc3339(w.time) << "</when></TimeStamp>\n"
        << "    <Point><coordinates>" << Coordinates(w.lon_lat) << "</coordinates></Point>\n"
        << "  </Placemark>\n";
  }
  out << "</Document>\n</kml>\n";
  return out.str();
}

}  // namespace zermelo::core
