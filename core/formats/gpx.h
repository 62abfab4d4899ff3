// A geographic Plan as a GPX 1.1 route, for chart plotters and handheld GPS units.
#pragma once

#include <string>

#include "core/common/status.h"
#include "core/plan/plan.h"

namespace zermelo::core {

// <gpx version="1.1" creator="Zermelo"> with <metadata> (name, description: speed, departure,
// arrival, warnings) and one <rte> whose <rtept lat= lon=> carry each waypoint's arrival <time>
// (RFC 3339), <name> ("WP00" the start, "WP01", ...) and <desc>; longitude 180 is written as
// -180, as GPX's [-180, 180) asks. Deterministic: no file creation time. All text is
// XML-escaped. INVALID_ARGUMENT when the plan is not geographic (plan_check.h).
Result<std::string> WriteGpx(const Plan& plan);

}  // namespace zermelo::core
