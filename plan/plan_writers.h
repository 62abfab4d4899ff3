// The files zermelo-plan writes on request: Slocum goto lists, GeoJSON, KML, GPX, CSV, Seaglider
// targets and the SVG map, each through core's exporters (core/formats/).
#pragma once

#include <string>
#include <vector>

#include "core/common/status.h"
#include "core/mission/mission.h"
#include "plan/mission_flags.h"

namespace zermelo::plan {

// Writes every file `outputs` names, in the order of the flags. --write-goto must name a file
// goto_lNN.ma: NN is the list number, and a plan longer than one file continues in
// goto_l(NN+1).ma beside it. Returns the paths written. INVALID_ARGUMENT starting with the flag
// when an exporter refuses the plan (the lon/lat formats need a forecast) or a file cannot be
// written.
core::Result<std::vector<std::string>> WriteOutputs(const OutputFlags& outputs,
                                                    const core::MissionResult& result);

// True when any output file is asked for.
bool WantsOutputs(const OutputFlags& outputs);

}  // namespace zermelo::plan
