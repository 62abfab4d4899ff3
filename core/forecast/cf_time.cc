#include "core/forecast/cf_time.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <optional>
#include <string>

namespace zermelo::core {
namespace {

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) {
    s.remove_prefix(1);
  }
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\0')) {
    s.remove_suffix(1);
  }
  return s;
}

std::string Lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return out;
}

std::optional<double> SecondsPerUnit(std::string_view unit) {
  const std::string u = Lower(unit);
  if (u == "seconds" || u == "second" || u == "secs" || u == "sec" || u == "s") return 1.0;
  if (u == "minutes" || u == "minute" || u == "mins" || u == "min") return 60.0;
  if (u == "hours" || u == "hour" || u == "hrs" || u == "hr" || u == "h") return 3600.0;
  if (u == "days" || u == "day" || u == "d") return 86400.0;
  return std::nullopt;
}

// Reads an unsigned integer of 1..max_digits digits at the front of `s` and consumes it.
std::optional<int> TakeInt(std::string_view& s, int max_digits) {
  // from_chars reads a sign too: "-321-1-2" was the year -321 (a fuzz finding).
  if (s.empty() || s.front() < '0' || s.front() > '9') return std::nullopt;
  int value = 0;
  const std::size_t limit = std::min(s.size(), static_cast<std::size_t>(max_digits));
  const auto [end, ec] = std::from_chars(s.data(), s.data() + limit, value);
  if (ec != std::errc() || end == s.data()) return std::nullopt;
  s.remove_prefix(static_cast<std::size_t>(end - s.data()));
  return value;
}

bool TakeChar(std::string_view& s, char c) {
  if (s.empty() || s.front() != c) return false;
  s.remove_prefix(1);
  return true;
}

// Parses "hh:mm[:ss[.fff]]" into seconds of the day.
std::optional<double> TakeTimeOfDay(std::string_view& s) {
  const auto hh = TakeInt(s, 2);
  if (!hh || !TakeChar(s, ':')) return std::nullopt;
  const auto mm = TakeInt(s, 2);
  if (!mm || *hh > 23 || *mm > 59) return std::nullopt;
  double seconds = 0.0;
  if (TakeChar(s, ':')) {
    const char* begin = s.data();
    const auto [end, ec] = std::from_chars(begin, begin + s.size(), seconds);
    if (ec != std::errc() || seconds < 0.0 || seconds >= 61.0) return std::nullopt;
    s.remove_prefix(static_cast<std::size_t>(end - begin));
  }
  return *hh * 3600.0 + *mm * 60.0 + seconds;
}

// Only UTC is accepted: an empty zone, "Z", "UTC", "GMT", "+00:00", "+0000", "+00" and "-00:00".
bool IsUtcZone(std::string_view zone) {
  zone = Trim(zone);
  return zone.empty() || zone == "Z" || zone == "z" || zone == "UTC" || zone == "GMT" ||
         zone == "+00:00" || zone == "+0000" || zone == "+00" || zone == "-00:00" || zone == "+0";
}

// Parses the reference date into Unix seconds.
std::optional<double> ParseReferenceDate(std::string_view s) {
  const auto year = TakeInt(s, 4);
  if (!year || !TakeChar(s, '-')) return std::nullopt;
  const auto month = TakeInt(s, 2);
  if (!month || !TakeChar(s, '-')) return std::nullopt;
  const auto day = TakeInt(s, 2);
  if (!day) return std::nullopt;
  const std::chrono::year_month_day ymd{std::chrono::year{*year},
                                        std::chrono::month{static_cast<unsigned>(*month)},
                                        std::chrono::day{static_cast<unsigned>(*day)}};
  if (!ymd.ok()) return std::nullopt;
  double seconds_of_day = 0.0;
  if (!s.empty() && (s.front() == 'T' || s.front() == ' ')) {
    std::string_view rest = s.substr(1);
    rest = Trim(rest);
    if (!rest.empty() && rest.front() >= '0' && rest.front() <= '9') {
      const auto tod = TakeTimeOfDay(rest);
      if (!tod) return std::nullopt;
      seconds_of_day = *tod;
      s = rest;
    }
  }
  if (!IsUtcZone(s)) return std::nullopt;
  const std::chrono::sys_days days{ymd};
  return static_cast<double>(days.time_since_epoch().count()) * 86400.0 + seconds_of_day;
}

bool IsSupportedCalendar(std::string_view calendar) {
  const std::string c = Lower(Trim(calendar));
  return c.empty() || c == "standard" || c == "gregorian" || c == "proleptic_gregorian";
}

Status Error(std::string_view variable, std::string_view what, std::string_view text) {
  return InvalidArgument("time variable '" + std::string(variable) + "': " + std::string(what) +
                         " '" + std::string(text) + "'");
}

}  // namespace

Result<CfTimeUnits> ParseCfTimeUnits(std::string_view variable, std::string_view units,
                                     std::string_view calendar) {
  if (!IsSupportedCalendar(calendar)) {
    return Error(variable, "unsupported calendar (only standard, gregorian, proleptic_gregorian)",
                 calendar);
  }
  const std::string_view text = Trim(units);
  const std::size_t since = Lower(text).find(" since ");
  if (since == std::string_view::npos) {
    return Error(variable, "time units are not '<unit> since <date>'", units);
  }
  const auto per_unit = SecondsPerUnit(Trim(text.substr(0, since)));
  if (!per_unit) {
    return Error(variable, "unsupported time unit (only seconds, minutes, hours, days)", units);
  }
  const auto reference = ParseReferenceDate(Trim(text.substr(since + 7)));
  if (!reference) {
    return Error(variable, "unparsable or non-UTC reference date in", units);
  }
  return CfTimeUnits{*per_unit, *reference};
}

}  // namespace zermelo::core
