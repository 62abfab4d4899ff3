// core::ParseRfc3339 / FormatRfc3339 (core/common/utc_time.h): the times pilots type, and every
// time the planner writes back (exports, messages). Properties: a parsed time is finite, formats
// to RFC 3339 that parses back to the same time rounded to the millisecond, and formatting is
// then a fixed point; any double (times read from files reach FormatRfc3339) formats without UB.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>

#include "core/common/utc_time.h"
#include "fuzz/fuzz_check.h"

namespace {

// Years 0000..9999: the range RFC 3339's four-digit year can write.
constexpr double kFirstUnixS = -62167219200.0;        // 0000-01-01T00:00:00Z
constexpr double kEndUnixS = 253402300800.0 - 0.001;  // 9999-12-31T23:59:59.999Z

void CheckRoundTrip(double unix_s, std::string_view source) {
  using zermelo::core::FormatRfc3339;
  using zermelo::core::ParseRfc3339;
  const std::string text = FormatRfc3339(unix_s);
  const std::optional<double> back = ParseRfc3339(text);
  FUZZ_CHECK(back.has_value(), "formatted '" + text + "' from " + std::string(source));
  const double millis = std::round(unix_s * 1000.0) / 1000.0;
  // Within a few ulps of a year-9999 time (3e-5 s), far below the millisecond written.
  FUZZ_CHECK(std::fabs(*back - millis) <= 2e-4, text + " from " + std::string(source));
  FUZZ_CHECK(FormatRfc3339(*back) == text, text + " is not a fixed point");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = zermelo::fuzz::AsText(data, size);
  if (const std::optional<double> unix_s = zermelo::core::ParseRfc3339(text)) {
    FUZZ_CHECK(std::isfinite(*unix_s), text);
    // A leap second or an offset can push a typed time just outside the four-digit years.
    if (*unix_s >= kFirstUnixS && *unix_s <= kEndUnixS) CheckRoundTrip(*unix_s, text);
  }
  if (size == sizeof(double)) {  // the same 8 bytes as any double, as a file's time axis holds
    double unix_s = 0.0;
    std::memcpy(&unix_s, data, sizeof unix_s);
    const std::string formatted = zermelo::core::FormatRfc3339(unix_s);
    FUZZ_CHECK(!formatted.empty(), "empty text");
    if (std::isfinite(unix_s) && unix_s >= kFirstUnixS && unix_s <= kEndUnixS) {
      CheckRoundTrip(unix_s, "a double");
    }
  }
  return 0;
}
