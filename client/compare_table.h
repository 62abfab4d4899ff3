// What `zermelo compare` prints: a line per model as its plan finishes, then the models' ETAs and
// the matrix of each route re-flown through every model, as text, CSV or JSON. gRPC-free.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "client/text_table.h"
#include "zermelo/v1/planner.pb.h"

namespace zermelo::client {

// "Nordic_subset: reached, ETA 2016-02-04T02:16:35Z (travel 1 d 14 h 17 min)", or the model's
// status: "nosuch: NOT_FOUND: forecast_ids[2]: no forecast 'nosuch' ...".
std::string FormatModelLine(const zermelo::v1::ModelResult& model);

// kText: the models (outcome, ETA, travel time), then the matrix (a row per route, a column per
// model flown through: the ETA and travel time, or "cannot fly [k]" with the reasons as numbered
// notes below), then the forecasts left out. kCsv: the matrix's cells, one row each (route,
// field, eta_utc, travel_time_s, cannot_fly). `models` by index (CompareResult.forecast_ids).
std::string FormatComparison(const std::vector<zermelo::v1::ModelResult>& models,
                             const zermelo::v1::CompareResult& result, TableForm form);

// {"models": [ModelResult...], "result": CompareResult (the map's text left out: it is in the
// file written), "files_written", and for scripts "eta_utc" (per model, null without a route)
// and "matrix_travel_time_s" ([route][field], null where it cannot fly)}.
nlohmann::json ComparisonJson(const std::vector<zermelo::v1::ModelResult>& models,
                              const zermelo::v1::CompareResult& result,
                              const std::vector<std::string>& files_written);

}  // namespace zermelo::client
