// A geographic Plan as a CSV table, one row per waypoint, for spreadsheets and the pilots' scripts.
#pragma once

#include <string>

#include "core/common/status.h"
#include "core/plan/plan.h"

namespace zermelo::core {

// The header
//   index,lon_deg,lat_deg,lon_ddmm,lat_ddmm,time,is_goal,leg_duration_s,leg_distance_m,
//   heading_deg,course_deg,current_east_mps,current_north_mps
// then one row per waypoint: lon/lat in degrees (7 decimals, about 1 cm) and in the Webb encoding
// (webb_ddmm.h), the arrival time (RFC 3339), is_goal (0 or 1), and the leg that ends there
// (empty cells for the start): duration (s, 3 decimals), distance over ground (m, 1 decimal),
// heading through the water and course over ground (degrees clockwise from north, 3 decimals) and
// the leg's mean current (m/s east and north, 4 decimals). Lines end in "\n"; no cell needs
// quoting. INVALID_ARGUMENT when the plan is not geographic (plan_check.h).
Result<std::string> WriteCsv(const Plan& plan);

}  // namespace zermelo::core
