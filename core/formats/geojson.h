// A geographic Plan as an RFC 7946 GeoJSON FeatureCollection, for web maps and GIS tools.
#pragma once

#include <string>

#include "core/common/status.h"
#include "core/plan/plan.h"

namespace zermelo::core {

// One LineString Feature, the route through every waypoint in [lon, lat] order (RFC 7946), with
// properties {kind: "route", field, speed_mps, depart, arrival (RFC 3339), travel_time_s,
// warnings}, then one Point Feature per waypoint with {kind: "waypoint", index, time (RFC 3339),
// time_unix_s, is_goal} and, after the start, the leg that ends there {leg_duration_s,
// leg_distance_m, heading_deg, course_deg, current_east_mps, current_north_mps}. Text that is not
// UTF-8 is replaced, never thrown. INVALID_ARGUMENT when the plan is not geographic
// (plan_check.h).
Result<std::string> WriteGeoJson(const Plan& plan);

}  // namespace zermelo::core
