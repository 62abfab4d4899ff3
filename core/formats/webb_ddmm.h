// The "Webb" degrees-and-decimal-minutes encoding of Slocum gliders (c_wpt_lat, m_gps_lon, the
// goto_l*.ma waypoints) and of Seaglider targets: one decimal number sign * (degrees * 100 +
// minutes), 0 <= minutes < 60, negative meaning west or south. So 44.655 deg N is 4439.3 and
// 124.102 deg W is -12406.12. Pure functions, safe from any thread.
#pragma once

#include <string>
#include <string_view>

#include "core/common/status.h"

namespace zermelo::core {

enum class WebbAxis { kLatitude, kLongitude };

// Minutes are written with this many decimals: 1e-4 minute is 0.185 m of latitude, so a value
// written and read back is within 0.5e-4 minute (about 0.09 m) of the original.
inline constexpr int kWebbMinuteDecimals = 4;

// Decimal degrees -> "[-]DDMM.MMMM" (latitude) or "[-]DDDMM.MMMM" (longitude), degrees
// zero-padded to 2 or 3 digits, minutes rounded to kWebbMinuteDecimals (a minute that rounds to
// 60 carries into the degrees). The value must be finite; the caller checks its range.
std::string FormatWebbDdmm(double decimal_deg, WebbAxis axis);

// A Webb number -> decimal degrees: s = sign(x), a = |x|, deg = floor(a / 100),
// min = a - 100 deg, s * (deg + min / 60). INVALID_ARGUMENT (naming `what` and the value) when
// minutes >= 60, |lat| > 90, |lon| > 180 or the value is not finite.
Result<double> DecodeWebbDdmm(double webb, WebbAxis axis, std::string_view what);

// The same from text as written in the files ("054.00", "-12406.12", "+4439.3"): the whole of
// `token` must be one decimal number.
Result<double> ParseWebbDdmm(std::string_view token, WebbAxis axis, std::string_view what);

}  // namespace zermelo::core
