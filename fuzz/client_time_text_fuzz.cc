// The CLI's time and number parsers (client/time_text.h): what a pilot types for --depart,
// --window, --step and every number flag. The first byte picks the parser. Properties: numbers
// and durations are finite; a parsed RFC 3339 time formats (to the second) and parses back to
// that second, and formatting is then a fixed point; a finite duration's travel-time text is not
// empty.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "client/time_text.h"
#include "fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace client = zermelo::client;
  if (size == 0) return 0;
  const std::string_view text = zermelo::fuzz::AsText(data + 1, size - 1);
  switch (data[0] % 3) {
    case 0: {
      const std::optional<double> number = client::ParseNumber(text);
      if (number) FUZZ_CHECK(std::isfinite(*number), text);
      break;
    }
    case 1: {
      const auto time = client::ParseRfc3339(text);
      if (!time) break;
      const std::string formatted = client::FormatRfc3339(*time);
      const auto back = client::ParseRfc3339(formatted);
      FUZZ_CHECK(back.has_value(), formatted + " from '" + std::string(text) + "'");
      const std::int64_t rounded = time->seconds() + (time->nanos() >= 500000000 ? 1 : 0);
      FUZZ_CHECK(back->seconds() == rounded && back->nanos() == 0, formatted);
      FUZZ_CHECK(client::FormatRfc3339(*back) == formatted, formatted);
      break;
    }
    default: {
      const std::optional<double> seconds = client::ParseDurationSeconds(text);
      if (!seconds) break;
      FUZZ_CHECK(std::isfinite(*seconds), text);
      FUZZ_CHECK(!client::FormatTravelTime(*seconds).empty(), text);
      break;
    }
  }
  return 0;
}
