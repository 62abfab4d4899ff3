// A plan's legs as the tests check them against the world: for a planar mission the leg itself;
// for a geographic one, its straight line in the mission's frame cut every `step_m` and each cut
// point taken back to lon/lat with GeographicLib's own azimuthal equidistant projection (not the
// planner's LocalFrame).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

#include <GeographicLib/AzimuthalEquidistant.hpp>
#include <GeographicLib/Geodesic.hpp>

#include "core/mission/mission.h"

namespace zermelo::test_support {

// Leg k's points (lon/lat for a forecast mission, else the frame's x, y), ends included.
inline std::vector<core::Vec2> LegSamples(const core::MissionResult& result, std::size_t k,
                                          double step_m = 100.0) {
  const core::PlanWaypoint& a = result.plan.waypoints[k];
  const core::PlanWaypoint& b = result.plan.waypoints[k + 1];
  if (!result.world->frame) return {a.local, b.local};
  const GeographicLib::AzimuthalEquidistant projection(GeographicLib::Geodesic::WGS84());
  const core::LonLat centre = result.world->frame->centre();
  const int n = std::max(1, static_cast<int>(std::ceil((b.local - a.local).norm() / step_m)));
  std::vector<core::Vec2> points;
  points.reserve(static_cast<std::size_t>(n) + 1);
  for (int i = 0; i <= n; ++i) {
    const core::Vec2 p = a.local + (b.local - a.local) * (static_cast<double>(i) / n);
    double lat = 0.0;
    double lon = 0.0;
    double azimuth = 0.0;
    double scale = 0.0;
    projection.Reverse(centre.lat_deg, centre.lon_deg, p.x(), p.y(), lat, lon, azimuth, scale);
    points.emplace_back(lon, lat);
  }
  return points;
}

// The same points as consecutive pieces.
inline std::vector<std::pair<core::Vec2, core::Vec2>> LegPieces(const core::MissionResult& result,
                                                                std::size_t k,
                                                                double step_m = 100.0) {
  const std::vector<core::Vec2> points = LegSamples(result, k, step_m);
  std::vector<std::pair<core::Vec2, core::Vec2>> pieces;
  pieces.reserve(points.size() - 1);
  for (std::size_t i = 0; i + 1 < points.size(); ++i) pieces.emplace_back(points[i], points[i + 1]);
  return pieces;
}

}  // namespace zermelo::test_support
