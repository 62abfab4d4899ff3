// The SVG map of a planned mission: its route over the currents and land it was planned through
// (core/formats/svg_map.h), as zermelo-plan writes it and the service returns it.
#pragma once

#include <string>
#include <vector>

#include "core/common/status.h"
#include "core/formats/svg_map.h"
#include "core/mission/mission.h"

namespace zermelo::core {

// INVALID_ARGUMENT when the result carries no world (nothing was planned) or the map's options
// are refused. `options.title` empty: the plan's field name.
Result<std::string> RenderMissionMap(const MissionResult& result, SvgMapOptions options = {});

// Several plans of one mission (a comparison of models): the first one's map, with the others'
// routes overlaid (put in its frame through their lon/lat) and every route in the legend, each
// named by its label. INVALID_ARGUMENT as above, for no route, more than kMaxOverlaidRoutes + 1
// of them, or labels that are not one per route.
Result<std::string> RenderComparisonMap(const std::vector<const MissionResult*>& routes,
                                        const std::vector<std::string>& labels,
                                        SvgMapOptions options = {});

}  // namespace zermelo::core
