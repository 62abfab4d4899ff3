// The SVG map of a planned mission: its route over the currents and land it was planned through
// (core/formats/svg_map.h), as zermelo-plan writes it and the service returns it.
#pragma once

#include <string>

#include "core/common/status.h"
#include "core/formats/svg_map.h"
#include "core/mission/mission.h"

namespace zermelo::core {

// INVALID_ARGUMENT when the result carries no world (nothing was planned) or the map's options
// are refused. `options.title` empty: the plan's field name.
Result<std::string> RenderMissionMap(const MissionResult& result, SvgMapOptions options = {});

}  // namespace zermelo::core
