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

}  // namespace zermelo::core
