#include "core/formats/webb_ddmm.h"

#include <array>
#include <charconv>
#include <cinttypes>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <system_error>

#include "core/common/format.h"
#include "core/common/safe_text.h"

namespace zermelo::core {
namespace {

constexpr std::int64_t kUnitsPerMinute = 10000;  // 10^kWebbMinuteDecimals
constexpr std::int64_t kUnitsPerDegree = 60 * kUnitsPerMinute;

std::string_view AxisName(WebbAxis axis) {
  return axis == WebbAxis::kLatitude ? "latitude" : "longitude";
}

}  // namespace

std::string FormatWebbDdmm(double decimal_deg, WebbAxis axis) {
  // Round once, in whole units of 1e-4 minute, so that 59.99996' becomes 1 degree 00.0000' and
  // never "60.0000".
  const std::int64_t units =
      std::llround(std::fabs(decimal_deg) * static_cast<double>(kUnitsPerDegree));
  const std::int64_t degrees = units / kUnitsPerDegree;
  const std::int64_t minute_units = units % kUnitsPerDegree;
  const bool negative = decimal_deg < 0.0 && units != 0;  // no "-00000.0000"
  std::array<char, 40> buffer{};
  const int written =
      std::snprintf(buffer.data(), buffer.size(), "%s%0*" PRId64 "%02" PRId64 ".%04" PRId64,
                    negative ? "-" : "", axis == WebbAxis::kLatitude ? 2 : 3, degrees,
                    minute_units / kUnitsPerMinute, minute_units % kUnitsPerMinute);
  return {buffer.data(), static_cast<std::size_t>(written)};
}

Result<double> DecodeWebbDdmm(double webb, WebbAxis axis, std::string_view what) {
  const std::string prefix = std::string(what) + " " + FormatNumber(webb) + ": ";
  if (!std::isfinite(webb)) return InvalidArgument(prefix + "not a finite number");
  const double magnitude = std::fabs(webb);
  const double degrees = std::floor(magnitude / 100.0);
  const double minutes = magnitude - 100.0 * degrees;
  if (minutes >= 60.0) {
    return InvalidArgument(prefix + "minutes must be below 60 (got " + FormatNumber(minutes) + ")");
  }
  const double decimal = degrees + minutes / 60.0;
  const double limit = axis == WebbAxis::kLatitude ? 90.0 : 180.0;
  if (decimal > limit) {
    return InvalidArgument(prefix + std::string(AxisName(axis)) + " must be within +-" +
                           FormatNumber(limit) + " degrees (got " + FormatNumber(decimal) + ")");
  }
  return webb < 0.0 ? -decimal : decimal;
}

Result<double> ParseWebbDdmm(std::string_view token, WebbAxis axis, std::string_view what) {
  std::string_view digits = token;
  if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
  double value = 0.0;
  const char* const end = digits.data() + digits.size();
  const auto [stop, error] = std::from_chars(digits.data(), end, value);
  if (digits.empty() || error != std::errc() || stop != end) {
    return InvalidArgument(std::string(what) + " " + QuoteText(token) + ": not a decimal number");
  }
  return DecodeWebbDdmm(value, axis, what);
}

}  // namespace zermelo::core
