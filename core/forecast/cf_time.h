// CF time coordinates ("<unit> since <date>") converted to seconds since the Unix epoch (UTC).
//
// Supported: units seconds/minutes/hours/days (and their CF abbreviations), reference dates
// "YYYY-MM-DD[( |T)hh:mm[:ss[.fff]]][Z|+00:00|UTC]", and the calendars standard, gregorian and
// proleptic_gregorian (treated alike: no file we read has dates before 1582). Pure functions, no
// netCDF calls, safe from any thread.
#pragma once

#include <string_view>

#include "core/common/status.h"

namespace zermelo::core {

// A parsed time unit: unix_s = reference_unix_s + value * seconds_per_unit.
struct CfTimeUnits {
  double seconds_per_unit = 1.0;
  double reference_unix_s = 0.0;

  double ToUnixSeconds(double value) const { return reference_unix_s + value * seconds_per_unit; }
  double FromUnixSeconds(double unix_s) const {
    return (unix_s - reference_unix_s) / seconds_per_unit;
  }
};

// Parses the `units` and `calendar` attributes of the time variable `variable` (an empty
// calendar means standard). INVALID_ARGUMENT naming the variable and the text for anything else,
// e.g. "months since ...", a non-UTC time zone, or calendar "360_day".
Result<CfTimeUnits> ParseCfTimeUnits(std::string_view variable, std::string_view units,
                                     std::string_view calendar = {});

}  // namespace zermelo::core
