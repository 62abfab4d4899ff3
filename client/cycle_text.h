// A forecast's cycle as the CLIs print it: its reference time, where that came from, and how old
// it is now. gRPC-free (zermelo-plan prints a plan's cycle as the client does).
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "zermelo/v1/common.pb.h"

namespace zermelo::client {

// Whole units, largest two: "2d 3h", "5h 12min", "42min", "<1min"; 3977 days are "3977d 10h".
// A negative age (a reference time ahead of this clock) is "in 3h 0min".
std::string FormatAge(double age_s);

// "2016-02-01T12:00:00Z", or "unknown" when the server found none.
std::string FormatReferenceTime(const zermelo::v1::ForecastCycle& cycle);

// Seconds from the reference time to `now_unix_s`; nullopt when it is unknown.
std::optional<double> CycleAgeSeconds(const zermelo::v1::ForecastCycle& cycle, double now_unix_s);

// "forecast cycle: 2016-02-01T12:00:00Z (variable forecast_reference_time)" or "forecast cycle:
// unknown (nothing in the file or its name says)", for the plan's text; "" without a cycle.
std::string FormatCycleLine(const zermelo::v1::ForecastCycle& cycle);

// Adds "age_s" and "age" (FormatAge) to every forecasts[k].cycle with a reference_time in a
// ListForecastsResponse's JSON (MessageToJson).
void AddCycleAges(nlohmann::json& forecast_list, double now_unix_s);

// The system clock, Unix seconds.
double NowUnixSeconds();

}  // namespace zermelo::client
