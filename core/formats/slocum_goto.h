// Slocum goto_list mission-argument files (goto_lNN.ma): the waypoints a Slocum glider steers
// through, loaded by a mission whose goto_list behavior says `args_from_file(enum) NN`. Format
// as in shared/data/slocum/README.md: a behavior_name=goto_list header, a <start:b_arg> block of
// `b_arg: name(unit) value` lines, a <start:waypoints> block of "lon lat" lines in the Webb
// encoding (webb_ddmm.h), and '#' comments anywhere. Pure functions, safe from any thread.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/common/status.h"
#include "core/geo/local_frame.h"
#include "core/plan/plan.h"

namespace zermelo::core {

struct GotoListOptions {
  int list_number = 10;             // the NN of goto_lNN.ma, 0..99
  int max_waypoints_per_file = 8;   // longer plans split across files list_number, +1, ...
  double capture_radius_m = 100.0;  // list_when_wpt_dist; at least 10 (the firmware's minimum)
  int num_legs_to_run = -2;         // -2 traverse once; -1 loop (only if one file holds the plan);
                                    // N > 0 run N legs
  // INVALID_ARGUMENT naming the field, e.g. "list_number: must be within 0..99 (got 100)".
  Status Validate() const;
};

struct GotoFile {
  std::string file_name;  // "goto_l10.ma"
  std::string text;
};

// The plan's waypoints after the start (the glider is at the start) as goto_list files: header,
// <start:b_arg> block (num_legs_to_run, start_when 0, list_stop_when 7, list_when_wpt_dist,
// initial_wpt 0, num_waypoints = lines in that file), <start:waypoints> longitude first in signed
// [-]DDDMM.MMMM and [-]DDMM.MMMM; comments with the plan's departure, ETA at each waypoint (RFC
// 3339) and for the whole plan. A plan of more than max_waypoints_per_file waypoints after the
// start is split into consecutive files, each traversed with the same num_legs_to_run; the pilot
// chains them in the mission. INVALID_ARGUMENT when the options are invalid, the plan is not
// geographic or has no waypoint after the start, the files would need a list number past 99, or
// num_legs_to_run is -1 (loop) for a plan that needs more than one file.
Result<std::vector<GotoFile>> WriteGotoLists(const Plan& plan, const GotoListOptions& options);

struct GotoList {
  std::vector<LonLat> waypoints;           // decoded, in file order: the first num_waypoints lines
  std::optional<double> capture_radius_m;  // list_when_wpt_dist, when the file gives it
  int num_legs_to_run = -1;                // -1 when the file leaves it out
  int initial_wpt = 0;
  int num_waypoints = 0;  // as declared (equals waypoints.size())
  // Every b_arg as read, "name(unit)" and value, in file order (start_when, list_stop_when, ...).
  std::vector<std::pair<std::string, double>> b_args;
  std::vector<std::string> warnings;  // e.g. more waypoint lines than num_waypoints
};

// Parses a goto_list file; `source_name` (a file name) starts every message. Accepts the real
// files in shared/data/slocum: header compared case-insensitively, '#' comments whole-line or
// trailing, tabs or spaces, blank lines, east longitudes without leading zeros; lines outside
// both blocks are ignored.
//
// Policy on num_waypoints, which the firmware reads as "the number of waypoint lines to use":
// more lines than num_waypoints (seen in files that were flown) keeps the first num_waypoints,
// as the glider would, and adds a warning naming the lines ignored; fewer lines, a missing
// num_waypoints(nodim), a missing header or block end, or a waypoint that is not two Webb numbers
// is INVALID_ARGUMENT "<source_name>:<line>: <reason>".
Result<GotoList> ParseGotoList(std::string_view text, std::string_view source_name);

// ParseGotoList of the file at `path` (named by `path` in messages). NOT_FOUND when unreadable.
Result<GotoList> ReadGotoList(const std::string& path);

}  // namespace zermelo::core
