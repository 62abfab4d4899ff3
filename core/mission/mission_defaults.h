// The mission defaults, written once: what a mission plans with when the caller leaves the
// glider's speed or the grid's spacing unset. core's MissionRequest starts from them, api/ fills
// an unset grid spacing from them, and the CLIs' flags (mission_cli/) send and show them.
// Constants only, so that mission_cli, which builds on no other part of core, may include it.
#pragma once

namespace zermelo::core {

struct MissionDefaults {
  double speed;         // through the water
  double grid_spacing;  // of the planning graph
};

// Over a forecast, in m/s and m: a Slocum glider's speed, and a graph a few times finer than the
// operational models' 4 to 20 km cells.
inline constexpr MissionDefaults kForecastDefaults{0.3, 2000.0};
// Over an analytic field, in its own units: DESIGN.md's jet benchmark.
inline constexpr MissionDefaults kAnalyticDefaults{0.5, 0.4};

}  // namespace zermelo::core
