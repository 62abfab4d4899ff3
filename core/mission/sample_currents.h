// Currents of a mission source at points, at one time and depth: what the service's
// SampleCurrents answers, for maps drawn by clients.
//
// Forecasts take (lon_deg, lat_deg) points and answer east/north m/s through the same
// interpolation a mission uses (a GriddedCurrentField over the points' area); analytic fields take
// their own (x, y) and answer their own components. Thread-safe: the source is only read.
#pragma once

#include <vector>

#include "core/common/status.h"
#include "core/common/vec2.h"
#include "core/mission/mission.h"

namespace zermelo::core {

struct CurrentAtPoint {
  bool valid = false;  // false on land, off the grid or outside the field's time span
  double east = 0.0;   // m/s east (x component for analytic fields)
  double north = 0.0;  // m/s north (y component)
};

// INVALID_ARGUMENT naming `points[k]` for a non-finite point or a latitude outside (-90, 90);
// errors building the field as PlanMission gives them. At most kMaxSamplePoints points.
Result<std::vector<CurrentAtPoint>> SampleCurrents(const MissionSource& source,
                                                   const std::vector<Vec2>& points, double time,
                                                   double depth_m);

inline constexpr std::size_t kMaxSamplePoints = 1000000;

}  // namespace zermelo::core
