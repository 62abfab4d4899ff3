// core::ParseCfTimeUnits (core/forecast/cf_time.h): a forecast file's time `units` and `calendar`
// attributes. The input is "units" or "units\ncalendar". Properties: a parsed unit is a known
// positive step and a finite reference; the reference written back as "<unit> since <RFC 3339>"
// parses to the same unit; errors are INVALID_ARGUMENT naming the variable.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/common/utc_time.h"
#include "core/forecast/cf_time.h"
#include "fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using zermelo::core::CfTimeUnits;
  using zermelo::core::ParseCfTimeUnits;
  const std::string_view input = zermelo::fuzz::AsText(data, size);
  const std::size_t newline = input.find('\n');
  const std::string_view units = input.substr(0, newline);
  const std::string_view calendar =
      newline == std::string_view::npos ? std::string_view() : input.substr(newline + 1);
  const zermelo::core::Result<CfTimeUnits> parsed = ParseCfTimeUnits("time", units, calendar);
  if (!parsed.ok()) {
    FUZZ_CHECK(parsed.status().code() == zermelo::core::StatusCode::kInvalidArgument,
               parsed.status().ToString());
    FUZZ_CHECK(parsed.status().message().starts_with("time variable 'time': "),
               parsed.status().message());
    return 0;
  }
  const double step = parsed->seconds_per_unit;
  FUZZ_CHECK(step == 1.0 || step == 60.0 || step == 3600.0 || step == 86400.0, input);
  FUZZ_CHECK(std::isfinite(parsed->reference_unix_s), input);
  // CF reference dates have 1..4 digit years; RFC 3339 writes 0000..9999, which the parser reads.
  const std::string reference = zermelo::core::FormatRfc3339(parsed->reference_unix_s);
  const std::string unit = step == 1.0      ? "seconds"
                           : step == 60.0   ? "minutes"
                           : step == 3600.0 ? "hours"
                                            : "days";
  const zermelo::core::Result<CfTimeUnits> again =
      ParseCfTimeUnits("time", unit + " since " + reference);
  FUZZ_CHECK(again.ok(), unit + " since " + reference + " (from '" + std::string(input) + "')");
  FUZZ_CHECK(again->seconds_per_unit == step, reference);
  FUZZ_CHECK(std::fabs(again->reference_unix_s - parsed->reference_unix_s) <= 5e-4,
             reference + " (from '" + std::string(input) + "')");
  // Converting a time there and back stays within double rounding.
  const double unix_s = parsed->ToUnixSeconds(1.0e6);
  FUZZ_CHECK(std::fabs(parsed->FromUnixSeconds(unix_s) - 1.0e6) <= 1e-3, input);
  return 0;
}
