#include "core/compare/route_reflight.h"

#include <string>
#include <vector>

#include "core/common/format.h"
#include "core/common/utc_time.h"
#include "core/route/leg_flight.h"

namespace zermelo::core {
namespace {

std::string PointText(const PlanWaypoint& w) {
  return "(" + FormatNumber(w.lon_lat.lon_deg) + ", " + FormatNumber(w.lon_lat.lat_deg) + ")";
}

std::string TimeText(double t, bool geographic) {
  return geographic ? FormatRfc3339(t) : FormatNumber(t);
}

// Why LegFlyer refused leg k: the checks of LegFlyer::FlyLeg, in its order, in words.
std::string WhyNot(const Plan& route, const std::vector<Vec2>& points, std::size_t k, double t0,
                   const MissionWorld& world, const EdgeCostOptions& cost) {
  const std::string leg = "leg " + std::to_string(k + 1) + " of " +
                          std::to_string(points.size() - 1) + ", " + PointText(route.waypoints[k]) +
                          " to " + PointText(route.waypoints[k + 1]) + ",";
  const Box domain = world.field->Domain();
  for (const std::size_t end : {k, k + 1}) {
    if (!domain.Contains(points[end])) {
      return "waypoint " + std::to_string(end) + " " + PointText(route.waypoints[end]) +
             " is outside the area of " + world.name;
    }
  }
  if (world.land && world.land->SegmentBlocked(points[k], points[k + 1])) {
    return leg + " crosses land in " + world.name;
  }
  if (world.obstacles && world.obstacles->SegmentBlocked(points[k], points[k + 1])) {
    return leg + " enters a keep-out zone";
  }
  FieldProbe probe(*world.field, world.depth_m);
  EdgeCost edge(cost, probe);
  if (!edge.TravelTime(points[k], points[k + 1], t0)) {
    return leg + " leaving " + TimeText(t0, route.geographic) +
           ", cannot be held against the current of " + world.name;
  }
  return leg + " leaving " + TimeText(t0, route.geographic) + ", arrives after the last time of " +
         world.name + " (" + TimeText(world.field->Span().end, route.geographic) + ")";
}

}  // namespace

RouteFlight ReFlyRoute(const Plan& route, const MissionWorld& world, const EdgeCostOptions& cost) {
  if (route.waypoints.size() < 2) return {std::nullopt, "the route has no waypoints"};
  if (!world.field) return {std::nullopt, world.name + " has no field to fly through"};
  std::vector<Vec2> points;
  points.reserve(route.waypoints.size());
  for (const PlanWaypoint& w : route.waypoints) {
    points.push_back(world.frame ? world.frame->ToLocal(w.lon_lat) : w.local);
  }
  const TimeWindow span = world.field->Span();
  if (!span.Contains(route.depart_time)) {
    return {std::nullopt, "the departure " + TimeText(route.depart_time, route.geographic) +
                              " is outside the time span of " + world.name};
  }
  const FlightContext context{world.field.get(), world.obstacles.get(), cost, world.depth_m};
  LegFlyer flyer(context);
  double t = route.depart_time;
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    const std::optional<double> leg = flyer.FlyLeg(points[k], points[k + 1], t);
    if (!leg) return {std::nullopt, WhyNot(route, points, k, t, world, cost)};
    t += *leg;
  }
  return {t, ""};
}

}  // namespace zermelo::core
