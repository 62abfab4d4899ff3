#include "tests/bench/flag_parsing.h"

#include <charconv>
#include <cmath>
#include <system_error>

#include "core/common/status_macros.h"

namespace zermelo::bench {
namespace {

constexpr double kMaxTimeoutS = 1.0e7;         // keeps steady_clock arithmetic far from overflow
constexpr double kMaxRelativeTolerance = 0.1;  // EdgeCostOptions::Validate's upper bound
constexpr std::size_t kMaxQuotedChars = 40;

}  // namespace

using core::InvalidArgument;
using core::Result;
using core::Status;
using core::Vec2;

std::optional<double> ParseFiniteNumber(std::string_view text) {
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::optional<int> ParseInt(std::string_view text) {
  int value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end) return std::nullopt;
  return value;
}

std::optional<Vec2> ParsePoint(std::string_view text) {
  const std::size_t comma = text.find(',');
  if (comma == std::string_view::npos) return std::nullopt;
  const std::optional<double> x = ParseFiniteNumber(text.substr(0, comma));
  const std::optional<double> y = ParseFiniteNumber(text.substr(comma + 1));
  if (!x || !y) return std::nullopt;
  return Vec2(*x, *y);
}

std::string Quote(std::string_view text) {
  std::string quoted = "'";
  for (std::size_t i = 0; i < text.size() && i < kMaxQuotedChars; ++i) {
    const char c = text[i];
    quoted += (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) ? '?' : c;
  }
  if (text.size() > kMaxQuotedChars) quoted += "...";
  return quoted + "'";
}

Status FlagError(std::string_view flag, const std::string& reason) {
  return InvalidArgument(std::string(flag) + ": " + reason);
}

Result<double> ParseNumberFlag(std::string_view flag, std::string_view text) {
  const std::optional<double> value = ParseFiniteNumber(text);
  if (!value) return FlagError(flag, "expected a finite number (got " + Quote(text) + ")");
  return *value;
}

Result<double> ParsePositiveFlag(std::string_view flag, std::string_view text) {
  Result<double> value = ParseNumberFlag(flag, text);
  if (value.ok() && !(*value > 0.0)) {
    return FlagError(flag, "must be positive (got " + FormatNumber(*value) + ")");
  }
  return value;
}

Result<int> ParseSectorsFlag(std::string_view text) {
  const std::optional<int> sectors = ParseInt(text);
  if (!sectors || *sectors < 1 || *sectors > 8) {
    return FlagError("--sectors", "expected an integer in 1..8 (got " + Quote(text) + ")");
  }
  return *sectors;
}

Result<core::SearchMethod> ParseMethodFlag(std::string_view text) {
  const std::optional<core::SearchMethod> method = core::ParseSearchMethod(text);
  if (!method) {
    return FlagError(
        "--method", "unknown method " + Quote(text) + " (expected tve, itve, atve, ztve or zatve)");
  }
  return *method;
}

Result<double> ParseToleranceFlag(std::string_view text) {
  Result<double> tolerance = ParseNumberFlag("--tolerance", text);
  if (tolerance.ok() && !(*tolerance > 0.0 && *tolerance < kMaxRelativeTolerance)) {
    return FlagError("--tolerance", "must be in (0, 0.1) (got " + FormatNumber(*tolerance) + ")");
  }
  return tolerance;
}

Result<double> ParseTimeoutFlag(std::string_view text) {
  Result<double> timeout = ParsePositiveFlag("--timeout-s", text);
  if (timeout.ok() && *timeout > kMaxTimeoutS) {
    return FlagError("--timeout-s", "must be at most 1e7 s (got " + FormatNumber(*timeout) + ")");
  }
  return timeout;
}

Status ApplySearchFlags(const std::optional<std::string>& tolerance, std::string_view method,
                        const std::optional<std::string>& timeout, core::EdgeCostOptions& cost,
                        core::SearchOptions& options, std::optional<double>& timeout_s) {
  if (tolerance) {
    ASSIGN_OR_RETURN(const double value, ParseToleranceFlag(*tolerance));
    cost.relative_tolerance = value;
  }
  ASSIGN_OR_RETURN(const core::SearchMethod parsed, ParseMethodFlag(method));
  options.method = parsed;
  if (timeout) {
    ASSIGN_OR_RETURN(const double value, ParseTimeoutFlag(*timeout));
    timeout_s = value;
  }
  return core::OkStatus();
}

}  // namespace zermelo::bench
