// A geographic Plan as a Seaglider `targets` file: the waypoints a Seaglider steers through.
//
// The format, as found (no vendor manual was in reach): the public agate toolbox
// (sfregosi/agate, utils/makeTargetsFile.m and readTargetsFile.m) writes header comment lines
// starting with "/", then one target per line
//   NAME lat=DDMM.MMMM lon=DDDMM.MMMM radius=R goto=NEXT
// with lat/lon in the same signed degrees-and-minutes encoding as Slocum (negative west/south),
// the radius in metres, and the last target's goto naming itself; its reader takes the target
// lines after the last "/" line. So every comment here comes first.
#pragma once

#include <string>

#include "core/common/status.h"
#include "core/plan/plan.h"

namespace zermelo::core {

struct SeagliderTargetsOptions {
  double radius_m = 2000.0;  // a target counts as reached inside it (agate's default)
  // INVALID_ARGUMENT naming the field: "radius_m: must be positive and finite (got 0)".
  Status Validate() const;
};

// The waypoints after the start (the glider is there), named WP01, WP02, ... as in the other
// writers, each going to the next and the last to itself; "/" comments first with the field,
// speed, departure and every target's ETA (RFC 3339). INVALID_ARGUMENT when the options are
// invalid or the plan is not geographic (plan_check.h).
Result<std::string> WriteSeagliderTargets(const Plan& plan, const SeagliderTargetsOptions& options);

}  // namespace zermelo::core
