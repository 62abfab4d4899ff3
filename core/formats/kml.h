// A geographic Plan as a KML 2.2 document, for Google Earth and the pilots' map tools.
#pragma once

#include <string>

#include "core/common/status.h"
#include "core/plan/plan.h"

namespace zermelo::core {

// A Document named after the field with a description (speed, departure, arrival, warnings), a
// "Route" Placemark whose LineString runs through every waypoint as "lon,lat,0", and one Point
// Placemark per waypoint named "WP00" (start), "WP01", ... with its arrival as a TimeStamp and
// the leg that ends there in its description. All text is XML-escaped. INVALID_ARGUMENT when the
// plan is not geographic (plan_check.h).
Result<std::string> WriteKml(const Plan& plan);

}  // namespace zermelo::core
