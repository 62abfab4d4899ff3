// What `forecasts`, `load` and `sample` print: the forecast list with cache use, a loaded
// forecast's description and load time, and currents per point.
#pragma once

#include <string>

#include "client/cycle_text.h"
#include "client/text_table.h"
#include "zermelo/v1/forecast.pb.h"

namespace zermelo::client {

// id, kind, loaded, area, time span, cycle (the reference time, "unknown" when the file does not
// say; blank when not loaded) and its age at `now_unix_s` (cycle_text.h), depth levels, MB in
// memory; then the cache's use (kText).
std::string FormatForecastList(const zermelo::v1::ListForecastsResponse& response,
                               TableForm form = TableForm::kText,
                               double now_unix_s = NowUnixSeconds());

// "loaded wcofs: <description> in 2.3 s"; evicted ids on a line of their own.
std::string FormatLoadResult(const zermelo::v1::LoadForecastResponse& response);

// Per point: position, east and north current, speed and direction (m/s, deg true).
std::string FormatSamples(const zermelo::v1::SampleCurrentsResponse& response,
                          TableForm form = TableForm::kText);

// "REGULAR", "CURVILINEAR", "ANALYTIC".
std::string KindName(zermelo::v1::ForecastKind kind);

}  // namespace zermelo::client
