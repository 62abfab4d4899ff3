#include "core/formats/geojson.h"

#include <cstddef>

#include <nlohmann/json.hpp>

#include "core/common/status_macros.h"
#include "core/common/utc_time.h"
#include "core/plan/plan_check.h"

namespace zermelo::core {
namespace {

using nlohmann::ordered_json;

ordered_json Position(const LonLat& p) {
  return ordered_json::array({p.lon_deg, p.lat_deg});
}

}  // namespace

Result<std::string> WriteGeoJson(const Plan& plan) {
  RETURN_IF_ERROR(CheckExportablePlan(plan, "GeoJSON"));
  ordered_json route = ordered_json::array();
  for (const PlanWaypoint& w : plan.waypoints) route.push_back(Position(w.lon_lat));

  ordered_json features = ordered_json::array();
  features.push_back({{"type", "Feature"},
                      {"geometry", {{"type", "LineString"}, {"coordinates", route}}},
                      {"properties",
                       {{"kind", "route"},
                        {"field", plan.field},
                        {"speed_mps", plan.speed},
                        {"depart", FormatRfc3339(plan.depart_time)},
                        {"arrival", FormatRfc3339(plan.arrival_time())},
                        {"travel_time_s", plan.travel_time},
                        {"warnings", plan.warnings}}}});
  for (std::size_t k = 0; k < plan.waypoints.size(); ++k) {
    const PlanWaypoint& w = plan.waypoints[k];
    ordered_json properties = {{"kind", "waypoint"},
                               {"index", k},
                               {"time", FormatRfc3339(w.time)},
                               {"time_unix_s", w.time},
                               {"is_goal", w.is_goal}};
    if (k > 0) {
      const PlanLeg& leg = plan.legs[k - 1];
      properties["leg_duration_s"] = leg.duration;
      properties["leg_distance_m"] = leg.distance;
      properties["heading_deg"] = leg.heading_deg;
      properties["course_deg"] = leg.course_deg;
      properties["current_east_mps"] = leg.mean_current.x();
      properties["current_north_mps"] = leg.mean_current.y();
    }
    features.push_back({{"type", "Feature"},
                        {"geometry", {{"type", "Point"}, {"coordinates", Position(w.lon_lat)}}},
                        {"properties", properties}});
  }
  const ordered_json collection = {{"type", "FeatureCollection"}, {"features", features}};
  return collection.dump(2, ' ', false, ordered_json::error_handler_t::replace) + "\n";
}

}  // namespace zermelo::core
