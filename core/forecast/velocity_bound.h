// The plausibility bound on forecast velocities: what no ocean current reaches. A file whose
// values pass it by far has a wrong scale_factor, wrong units or an undeclared fill value, and
// planning through it would route gliders through nonsense. Internal to core/forecast.
#pragma once

#include <span>
#include <string>

#include "core/common/status.h"

namespace zermelo::core {

// m/s, for |u| and |v| each. The fastest tidal races (Saltstraumen, Skookumchuck) run near
// 8 m/s, ocean currents below 3 m/s; 20 leaves room for any real model and none for 3e38.
inline constexpr double kMaxCurrentMps = 20.0;

// INVALID_ARGUMENT "<file>: velocity '<variable>' is <value> m/s at index <i> ..." for the first
// finite value of `u` (named u_name) or `v` with magnitude above kMaxCurrentMps; NaN (no data:
// fill, missing, out of valid range) is skipped.
Status CheckVelocityBound(const std::string& file, const std::string& u_name,
                          std::span<const float> u, const std::string& v_name,
                          std::span<const float> v);

}  // namespace zermelo::core
