#include "core/common/utc_time.h"

#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "core/common/format.h"

namespace zermelo::core {
namespace {

// RFC 3339 writes the years 0000..9999: 0000-01-01T00:00:00Z and 10000-01-01T00:00:00Z.
constexpr double kFirstFormattableS = -62167219200.0;
constexpr double kEndFormattableS = 253402300800.0;

// Exactly `digits` decimal digits.
std::optional<int> TakeDigits(std::string_view& s, std::size_t digits) {
  if (s.size() < digits) return std::nullopt;
  int value = 0;
  for (std::size_t i = 0; i < digits; ++i) {
    if (s[i] < '0' || s[i] > '9') return std::nullopt;
    value = value * 10 + (s[i] - '0');
  }
  s.remove_prefix(digits);
  return value;
}

bool Take(std::string_view& s, char c) {
  if (s.empty() || s.front() != c) return false;
  s.remove_prefix(1);
  return true;
}

}  // namespace

std::optional<double> ParseRfc3339(std::string_view text) {
  std::string_view s = text;
  const auto year = TakeDigits(s, 4);
  if (!year || !Take(s, '-')) return std::nullopt;
  const auto month = TakeDigits(s, 2);
  if (!month || !Take(s, '-')) return std::nullopt;
  const auto day = TakeDigits(s, 2);
  if (!day || !(Take(s, 'T') || Take(s, 't') || Take(s, ' '))) return std::nullopt;
  const auto hour = TakeDigits(s, 2);
  if (!hour || !Take(s, ':')) return std::nullopt;
  const auto minute = TakeDigits(s, 2);
  if (!minute || !Take(s, ':')) return std::nullopt;
  const auto second = TakeDigits(s, 2);
  if (!second) return std::nullopt;
  double fraction = 0.0;
  if (Take(s, '.')) {
    double scale = 0.1;
    std::size_t digits = 0;
    while (!s.empty() && s.front() >= '0' && s.front() <= '9') {
      fraction += scale * (s.front() - '0');
      scale *= 0.1;
      s.remove_prefix(1);
      ++digits;
    }
    if (digits == 0) return std::nullopt;
  }
  int offset_minutes = 0;
  if (Take(s, 'Z') || Take(s, 'z')) {
    // UTC
  } else if (!s.empty() && (s.front() == '+' || s.front() == '-')) {
    const int sign = s.front() == '+' ? 1 : -1;
    s.remove_prefix(1);
    const auto off_h = TakeDigits(s, 2);
    if (!off_h || !Take(s, ':')) return std::nullopt;
    const auto off_m = TakeDigits(s, 2);
    if (!off_m || *off_h > 23 || *off_m > 59) return std::nullopt;
    offset_minutes = sign * (*off_h * 60 + *off_m);
  } else {
    return std::nullopt;
  }
  if (!s.empty()) return std::nullopt;
  const std::chrono::year_month_day ymd{std::chrono::year(*year),
                                        std::chrono::month(static_cast<unsigned>(*month)),
                                        std::chrono::day(static_cast<unsigned>(*day))};
  if (!ymd.ok() || *hour > 23 || *minute > 59 || *second > 60) return std::nullopt;
  // A leap second (:60) is folded onto the next second, as POSIX time does.
  const std::chrono::sys_days days{ymd};
  const double day_s = static_cast<double>(days.time_since_epoch().count()) * 86400.0;
  return day_s + *hour * 3600.0 + *minute * 60.0 + *second + fraction - offset_minutes * 60.0;
}

std::string FormatRfc3339(double unix_s) {
  const double millis_total = std::round(unix_s * 1000.0);
  // A time read from a file can be anything: beyond the four-digit years (or NaN) it is written
  // as the number it is, rather than cast past int64's range (undefined behaviour).
  if (!(millis_total >= kFirstFormattableS * 1000.0 && millis_total < kEndFormattableS * 1000.0)) {
    return FormatNumber(unix_s) + " s since 1970-01-01T00:00:00Z (outside years 0000..9999)";
  }
  const auto whole_s = static_cast<std::int64_t>(std::floor(millis_total / 1000.0));
  const auto millis = static_cast<int>(millis_total - static_cast<double>(whole_s) * 1000.0);
  const std::chrono::sys_seconds time{std::chrono::seconds(whole_s)};
  const auto days = std::chrono::floor<std::chrono::days>(time);
  const std::chrono::year_month_day ymd{days};
  const std::chrono::hh_mm_ss hms{time - days};
  std::array<char, 40> buffer{};
  const int year = static_cast<int>(ymd.year());
  const auto month = static_cast<unsigned>(ymd.month());
  const auto day = static_cast<unsigned>(ymd.day());
  const auto hour = static_cast<int>(hms.hours().count());
  const auto minute = static_cast<int>(hms.minutes().count());
  const auto second = static_cast<int>(hms.seconds().count());
  if (millis == 0) {
    std::snprintf(buffer.data(), buffer.size(), "%04d-%02u-%02uT%02d:%02d:%02dZ", year, month, day,
                  hour, minute, second);
  } else {
    std::snprintf(buffer.data(), buffer.size(), "%04d-%02u-%02uT%02d:%02d:%02d.%03dZ", year, month,
                  day, hour, minute, second, millis);
  }
  return buffer.data();
}

}  // namespace zermelo::core
