// The ETA spread in one line, for the SVG map's legend: the P10, P50 and P90 travel times (hours
// for forecasts, field units for analytic fields), the share that cannot fly and the members,
//   "ETA spread of 100 members: P10 20.5 h · P50 22.1 h · P90 24.0 h · 3% cannot fly"
// with "stopped after 40" when a deadline or cancellation cut it short, and "—" for a quantile
// the route is not flown that often.
#pragma once

#include <string>

#include "core/spread/eta_spread.h"

namespace zermelo::core {

std::string EtaSpreadLine(const EtaSpread& spread, bool geographic);

}  // namespace zermelo::core
