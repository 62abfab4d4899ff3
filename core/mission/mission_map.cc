#include "core/mission/mission_map.h"

#include <utility>

#include "core/spread/spread_text.h"

namespace zermelo::core {

Result<std::string> RenderMissionMap(const MissionResult& result, SvgMapOptions options) {
  if (!result.world) return InvalidArgument("the plan has no field to draw");
  SvgMapInput input;
  input.plan = &result.plan;
  input.field = result.world->field.get();
  input.depth_m = result.world->depth_m;
  input.land = result.world->land ? result.world->land.get() : result.world->obstacles.get();
  if (result.world->keep_out) input.keep_out = &result.world->keep_out->zones();
  input.frame = result.world->frame ? &*result.world->frame : nullptr;
  if (result.eta_spread) {
    input.eta_spread = EtaSpreadLine(*result.eta_spread, result.plan.geographic);
  }
  if (options.title.empty()) options.title = result.plan.field;
  return RenderSvgMap(input, options);
}

Result<std::string> RenderComparisonMap(const std::vector<const MissionResult*>& routes,
                                        const std::vector<std::string>& labels,
                                        SvgMapOptions options) {
  if (routes.empty()) return InvalidArgument("routes: none to draw");
  if (routes.size() > kMaxOverlaidRoutes + 1) {
    return InvalidArgument("routes: at most " + std::to_string(kMaxOverlaidRoutes + 1) +
                           " on one map (got " + std::to_string(routes.size()) + ")");
  }
  if (labels.size() != routes.size()) return InvalidArgument("labels: one per route");
  const MissionResult& first = *routes.front();
  if (!first.world) return InvalidArgument("the plan has no field to draw");
  // The other routes in the first one's frame (missions of one request share its centre, but
  // the map must not rely on it).
  std::vector<Plan> others;
  others.reserve(routes.size() - 1);
  for (std::size_t k = 1; k < routes.size(); ++k) {
    Plan plan = routes[k]->plan;
    if (first.world->frame) {
      for (PlanWaypoint& w : plan.waypoints) w.local = first.world->frame->ToLocal(w.lon_lat);
    }
    others.push_back(std::move(plan));
  }
  SvgMapInput input;
  input.plan = &first.plan;
  input.field = first.world->field.get();
  input.depth_m = first.world->depth_m;
  input.land = first.world->land ? first.world->land.get() : first.world->obstacles.get();
  if (first.world->keep_out) input.keep_out = &first.world->keep_out->zones();
  input.frame = first.world->frame ? &*first.world->frame : nullptr;
  input.plan_label = labels.front();
  for (std::size_t k = 0; k < others.size(); ++k) {
    input.overlaid.push_back({&others[k], labels[k + 1]});
  }
  if (options.title.empty()) options.title = "Routes compared across models";
  return RenderSvgMap(input, options);
}

}  // namespace zermelo::core
