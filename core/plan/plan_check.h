// The precondition every lon/lat writer shares: a geographic plan it can write. Without it a writer
// would put an analytic field's x, y where readers expect degrees.
#pragma once

#include <string_view>

#include "core/common/status.h"
#include "core/plan/plan.h"

namespace zermelo::core {

// OK when `plan` is geographic, has at least 2 waypoints (start and goal), one leg fewer than
// waypoints, and finite times and lon/lat within +-180 / +-90 degrees. Otherwise INVALID_ARGUMENT
// naming `writer` (e.g. "GPX") and the field at fault.
Status CheckExportablePlan(const Plan& plan, std::string_view writer);

}  // namespace zermelo::core
