// core::ParseWebbDdmm / DecodeWebbDdmm / FormatWebbDdmm (core/formats/webb_ddmm.h): the
// degrees-and-minutes numbers of goto files and Seaglider targets. The first byte picks the axis,
// the rest is the token. Properties: a parsed value is finite and within +-90 / +-180 degrees;
// formatted back it parses to within half a written unit (0.5e-4 minute), and formatting that is
// a fixed point; errors are INVALID_ARGUMENT naming the field.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/formats/webb_ddmm.h"
#include "fuzz/fuzz_check.h"

namespace {

using zermelo::core::WebbAxis;

void CheckValue(double deg, WebbAxis axis, std::string_view source) {
  const double limit = axis == WebbAxis::kLatitude ? 90.0 : 180.0;
  FUZZ_CHECK(std::isfinite(deg) && std::fabs(deg) <= limit, source);
  const std::string text = zermelo::core::FormatWebbDdmm(deg, axis);
  const zermelo::core::Result<double> back = zermelo::core::ParseWebbDdmm(text, axis, "lat");
  FUZZ_CHECK(back.ok(), text + " from '" + std::string(source) +
                            "': " + (back.ok() ? std::string() : back.status().message()));
  // Half a unit of 1e-4 minute, plus the double rounding of a 5-digit number.
  FUZZ_CHECK(std::fabs(*back - deg) <= 0.5e-4 / 60.0 + 1e-9, text + " from " + std::string(source));
  FUZZ_CHECK(zermelo::core::FormatWebbDdmm(*back, axis) == text, text + " is not a fixed point");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const WebbAxis axis = (data[0] & 1) != 0 ? WebbAxis::kLongitude : WebbAxis::kLatitude;
  const std::string_view token = zermelo::fuzz::AsText(data + 1, size - 1);
  const zermelo::core::Result<double> parsed = zermelo::core::ParseWebbDdmm(token, axis, "wpt");
  if (!parsed.ok()) {
    FUZZ_CHECK(parsed.status().code() == zermelo::core::StatusCode::kInvalidArgument,
               parsed.status().ToString());
    FUZZ_CHECK(parsed.status().message().starts_with("wpt "), parsed.status().message());
    return 0;
  }
  CheckValue(*parsed, axis, token);
  return 0;
}
