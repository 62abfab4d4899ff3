// The plan as a pilot reads it: a waypoint table (decimal degrees and the glider's DDMM.MMMM,
// arrival UTC, heading to steer and course over ground, leg duration, mean current, goal mark),
// the ETA line, warnings and, when unreachable, the reason. Analytic fields print x, y and the
// field's own times. The departure search's best departure and sample table are here too.
#pragma once

#include <string>

#include "client/text_table.h"
#include "zermelo/v1/mission.pb.h"
#include "zermelo/v1/planner.pb.h"

namespace zermelo::client {

// Slocum/Webb DDMM.MMMM as goto files write lon/lat: -124.5 -> "-12430.0000", 48.25 ->
// "4815.0000" (3 degree digits for longitude, 2 for latitude; rounded once, never "60.0000").
std::string FormatDdmm(double decimal_deg, bool latitude);

// "2024-10-31T11:23:45Z" or, for an analytic field, "t=8.5183"; "-" when unset.
std::string FormatTime(const zermelo::v1::Time& time);

// "3 d 11 h 24 min" or, for an analytic field, "8.5183"; "-" when unset.
std::string FormatSpan(const zermelo::v1::TimeSpan& span);

// The waypoint table; row k's leg columns describe the leg that arrives at waypoint k (from
// k - 1), so the start's are blank.
std::string FormatWaypointTable(const zermelo::v1::Plan& plan, TableForm form = TableForm::kText);

// "ETA 2024-10-31T11:23:45Z (travel 3 d 11 h 24 min, 12 waypoints)".
std::string FormatEtaLine(const zermelo::v1::Plan& plan);

// "travel times: graph 8.6493, smoothed 8.5725, refined 8.5245, optimal control 8.5181 (seed
// used)" for a smoothed or refined plan, each stage only where the plan has it; "" for a plan
// as searched.
std::string FormatStageTimesLine(const zermelo::v1::Plan& plan);

// "ETA spread (100 members, seed 1): P10 ...  P50 ...  P90 ...", then the travel times, the
// earliest and latest arrivals and how many members cannot fly (and, when stopped, after how many).
std::string FormatEtaSpreadLines(const zermelo::v1::EtaSpread& spread);

// Everything `plan` prints on stdout for a result: the table, ETA, the stages' travel times, the
// ETA spread when there is one and warnings when reached;
// "unreachable: <reason>" otherwise.
std::string FormatPlanResult(const zermelo::v1::PlanResult& result);

// One streamed departure sample: "depart 2024-10-29T01:00:00Z  travel 3 d 2 h 5 min  grid 4000 m"
// or "depart ... excluded: <why>", "(refinement)" for Brent's evaluations. The grid is the one
// `request` gives that evaluation: the window's samples fly window.sample_grid_spacing_m (when
// set), Brent's refinements the mission's own grid.
std::string FormatDepartureSample(const zermelo::v1::DepartureSample& sample,
                                  const zermelo::v1::OptimizeDepartureRequest& request);

// The best departure, a warning when it lies within a tenth of a step of the window's edge (the
// optimum may be outside it), the samples' table with each one's grid, then FormatPlanResult of
// its plan.
std::string FormatDepartureResult(const zermelo::v1::DepartureResult& result,
                                  const zermelo::v1::OptimizeDepartureRequest& request);

}  // namespace zermelo::client
