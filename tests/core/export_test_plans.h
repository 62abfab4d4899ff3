// Plans for the writers' tests: routes laid out in metres of a LocalFrame and converted to lon/lat,
// with times and legs that follow from the layout, so each test knows what it should read back.
#pragma once

#include <cmath>
#include <cstddef>
#include <numbers>
#include <string>
#include <vector>

#include "core/geo/local_frame.h"
#include "core/plan/plan.h"

namespace zermelo::core::export_test {

inline constexpr double kDepartUnixS = 1730160000.25;  // 2024-10-29T00:00:00.250Z

// A plan through `local_m` (the start first) around `centre`, flown at 0.3 m/s over ground with a
// small current; every third waypoint and the last are goals.
inline Plan MakePlan(const LonLat& centre, const std::vector<Vec2>& local_m) {
  const LocalFrame frame(centre);
  Plan plan;
  plan.geographic = true;
  plan.field = "WCOFS_subset.nc";
  plan.speed = 0.3;
  plan.depart_time = kDepartUnixS;
  double t = kDepartUnixS;
  for (std::size_t k = 0; k < local_m.size(); ++k) {
    if (k > 0) {
      const Vec2 d = local_m[k] - local_m[k - 1];
      PlanLeg leg;
      leg.distance = d.norm();
      leg.duration = leg.distance / 0.3;
      leg.course_deg =
          std::fmod(std::atan2(d.x(), d.y()) * 180.0 / std::numbers::pi + 360.0, 360.0);
      leg.heading_deg = std::fmod(leg.course_deg + 7.5, 360.0);
      leg.mean_current = Vec2(0.01 * static_cast<double>(k), -0.02);
      plan.legs.push_back(leg);
      t += leg.duration;
    }
    PlanWaypoint w;
    w.local = local_m[k];
    w.lon_lat = frame.ToGeographic(local_m[k]);
    w.time = t;
    w.is_goal = k > 0 && (k % 3 == 0 || k + 1 == local_m.size());
    plan.waypoints.push_back(w);
  }
  plan.travel_time = t - kDepartUnixS;
  plan.warnings = {"last forecast step held from 2024-10-30T00:00:00Z"};
  return plan;
}

// `count` waypoints on a zig-zag west from off Newport, Oregon (west longitudes, north latitudes).
inline Plan NewportPlan(std::size_t count) {
  std::vector<Vec2> local;
  for (std::size_t k = 0; k < count; ++k) {
    const double x = -7300.0 * static_cast<double>(k);
    local.emplace_back(x, (k % 2 == 0 ? 1.0 : -1.0) * 2100.0 + 13.7 * static_cast<double>(k));
  }
  return MakePlan({-124.102, 44.655}, local);
}

// A loop around (0, 0): waypoints in all four quadrants, within a degree of the prime meridian
// and the equator, where the Webb encoding's signs and leading zeros matter.
inline Plan EquatorPlan() {
  std::vector<Vec2> local;
  for (int k = 0; k <= 8; ++k) {
    const double a = k * std::numbers::pi / 4.0 + 0.3;
    const double r_m = (k == 0 ? 900.0 : 60000.0 + 5000.0 * k);
    local.emplace_back(r_m * std::cos(a), r_m * std::sin(a));
  }
  return MakePlan({0.0, 0.0}, local);
}

// A plan over the meandering jet: x, y of the field, dimensionless time.
inline Plan AnalyticPlan() {
  Plan plan = MakePlan({0.0, 0.0}, {Vec2(1.2, -2.0), Vec2(5.0, 0.0), Vec2(8.8, 2.0)});
  plan.geographic = false;
  plan.field = "meandering_jet";
  for (PlanWaypoint& w : plan.waypoints) w.lon_lat = {w.local.x(), w.local.y()};
  return plan;
}

}  // namespace zermelo::core::export_test
