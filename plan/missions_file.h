// A fleet's missions for batch planning (zermelo-plan --missions FILE): a JSON object
//   {"defaults": {KEY: VALUE, ...}, "missions": [{"id": "ID", KEY: VALUE, ...}, ...]}
// where each KEY is one of zermelo-plan's flags without "--" ("forecast", "start", "goal",
// "depart", "path", ...) and its VALUE is a string or number (the flag's value), true (a flag
// without value), false or null (leave out a default), or an array of strings and numbers (the
// flag repeated, as for "goal"). A mission's keys override the defaults' keys of the same name.
// Each mission is exactly the zermelo-plan command line those keys spell, so a batch uses the
// vocabulary and the checks of a single plan.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/status.h"

namespace zermelo::plan {

// The files a mission writes (--geojson, --goto, ...); batch planning puts a relative
// path under the output directory.
inline constexpr std::array<std::string_view, 7> kOutputFileKeys = {"goto", "geojson", "kml", "gpx",
                                                                    "csv",  "targets", "svg"};

struct PlannedMission {
  std::string id;                 // [A-Za-z0-9._-], 1..64 characters, not starting with '.'
  std::vector<std::string> args;  // zermelo-plan's arguments ("--key=value", "--flag")
};

// The missions of `text` in file order, each with its arguments (defaults first, then its
// own); output-file paths that are relative are put under `out_dir`. INVALID_ARGUMENT naming
// the mission (by id or index) and the key for a malformed file, a bad or repeated id, a key
// that is not a flag's name, a value of the wrong kind, or a key batch planning sets itself
// ("json", "output": every result is JSON).
core::Result<std::vector<PlannedMission>> ParseMissionsFile(const std::string& text,
                                                            const std::string& out_dir);

// The indices of the missions that shard `index` of `count` plans: every count-th mission,
// starting at `index` (round robin, so shards of a sorted sweep get similar work).
std::vector<std::size_t> ShardMissions(std::size_t missions, std::size_t index, std::size_t count);

}  // namespace zermelo::plan
