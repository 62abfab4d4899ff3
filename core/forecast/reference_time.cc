#include "core/forecast/reference_time.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <netcdf.h>

#include "core/forecast/cf_time.h"
#include "core/forecast/nc_file.h"

namespace zermelo::core {
namespace {

constexpr double kMaxCycleAgeSeconds = 16.0 * 86400.0;

bool IsDigit(char c) {
  return c >= '0' && c <= '9';
}

char Lower(char c) {
  return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c;
}

// The digits at text[at, at + n) as a number, or nullopt when any is not a digit.
std::optional<int> Digits(std::string_view text, std::size_t at, std::size_t n) {
  if (at + n > text.size()) return std::nullopt;
  int value = 0;
  for (std::size_t i = at; i < at + n; ++i) {
    if (!IsDigit(text[i])) return std::nullopt;
    value = value * 10 + (text[i] - '0');
  }
  return value;
}

std::optional<double> DateTime(int year, int month, int day, int hour, int minute) {
  if (month < 1 || month > 12 || day < 1 || day > 31 || hour > 23 || minute > 59) {
    return std::nullopt;
  }
  const std::chrono::year_month_day ymd{std::chrono::year{year},
                                        std::chrono::month{static_cast<unsigned>(month)},
                                        std::chrono::day{static_cast<unsigned>(day)}};
  if (!ymd.ok()) return std::nullopt;
  const std::chrono::sys_days days{ymd};
  return static_cast<double>(days.time_since_epoch().count()) * 86400.0 + hour * 3600.0 +
         minute * 60.0;
}

// The date at text[at...] (YYYYMMDD or YYYY-MM-DD) and an hour after it ([T_-]?hh[mm]), if any.
std::optional<double> DateAt(std::string_view text, std::size_t at) {
  const auto year = Digits(text, at, 4);
  if (!year) return std::nullopt;
  std::size_t next = at + 4;
  const bool dashed = next < text.size() && text[next] == '-';
  if (dashed) ++next;
  const auto month = Digits(text, next, 2);
  next += 2;
  if (dashed && (next >= text.size() || text[next] != '-')) return std::nullopt;
  if (dashed) ++next;
  const auto day = Digits(text, next, 2);
  next += 2;
  if (!month || !day || (next < text.size() && IsDigit(text[next]))) return std::nullopt;
  int hour = 0;
  int minute = 0;
  std::size_t hour_at = next;
  if (hour_at < text.size() && (text[hour_at] == 'T' || text[hour_at] == 't' ||
                                text[hour_at] == '_' || text[hour_at] == '-')) {
    ++hour_at;
  }
  if (const auto hh = Digits(text, hour_at, 2)) {
    const auto mm = Digits(text, hour_at + 2, 2);
    const std::size_t end = hour_at + (mm ? 4 : 2);
    const bool alone = end >= text.size() || !IsDigit(text[end]);
    if (alone && *hh <= 23 && (!mm || *mm <= 59)) {
      hour = *hh;
      minute = mm.value_or(0);
    }
  }
  return DateTime(*year, *month, *day, hour, minute);
}

// The text of a global attribute (char) or its number (a numeric attribute).
std::optional<double> GlobalAttributeTime(const NcFile& file, const char* name) {
  if (const auto text = file.TextAttribute(NC_GLOBAL, name)) return ParseAttributeTime(*text);
  if (const auto number = file.NumberAttribute(NC_GLOBAL, name)) {
    if (std::isfinite(*number) && *number > 0.0) return *number;
  }
  return std::nullopt;
}

// The first value of a variable (scalar or not), unpacked, in Unix seconds by its CF units.
std::optional<double> FirstValueTime(const NcFile& file, int varid) {
  const auto units = file.TextAttribute(varid, "units");
  if (!units) return std::nullopt;
  const std::string name = file.VariableName(varid);
  const auto calendar = file.TextAttribute(varid, "calendar");
  const Result<CfTimeUnits> parsed = ParseCfTimeUnits(name, *units, calendar.value_or(""));
  if (!parsed.ok() || !file.IsNumeric(varid)) return std::nullopt;
  const std::size_t rank = file.VariableDims(varid).size();
  const std::vector<std::size_t> start(std::max<std::size_t>(rank, 1), 0);
  const std::vector<std::size_t> count(std::max<std::size_t>(rank, 1), 1);
  double raw = 0.0;
  if (!file.ReadRaw(varid, start, count, &raw).ok()) return std::nullopt;
  const double value = raw * file.NumberAttribute(varid, "scale_factor").value_or(1.0) +
                       file.NumberAttribute(varid, "add_offset").value_or(0.0);
  if (!std::isfinite(value)) return std::nullopt;
  return parsed->ToUnixSeconds(value);
}

bool IsTimeAxis(const NcFile& file, int varid) {
  if (file.VariableDims(varid).size() != 1) return false;
  const std::string name = file.VariableName(varid);
  return name == "time" || name == "ocean_time" ||
         file.TextAttribute(varid, "standard_name") == std::optional<std::string>("time") ||
         file.TextAttribute(varid, "axis") == std::optional<std::string>("T");
}

ReferenceTime Found(double unix_s, ReferenceTimeSource source, std::string detail) {
  return ReferenceTime{unix_s, source, std::move(detail)};
}

}  // namespace

std::string_view ReferenceTimeSourceName(ReferenceTimeSource source) {
  switch (source) {
    case ReferenceTimeSource::kCfVariable:
      return "cf_variable";
    case ReferenceTimeSource::kGlobalAttribute:
      return "global_attribute";
    case ReferenceTimeSource::kGradsStart:
      return "grads_start";
    case ReferenceTimeSource::kTimeUnitsOrigin:
      return "time_units_origin";
    case ReferenceTimeSource::kFileName:
      return "file_name";
    case ReferenceTimeSource::kUnknown:
      break;
  }
  return "unknown";
}

std::optional<double> ParseAttributeTime(std::string_view text) {
  while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
  while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
  if (text.empty()) return std::nullopt;
  bool all_digits = true;
  for (const char c : text) all_digits = all_digits && IsDigit(c);
  if (all_digits) {
    std::int64_t seconds = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), seconds);
    if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
    return static_cast<double>(seconds);
  }
  // A CF reference date is what follows "since" in units: reuse that parser.
  const Result<CfTimeUnits> units =
      ParseCfTimeUnits("attribute", "seconds since " + std::string(text));
  if (!units.ok()) return std::nullopt;
  return units->reference_unix_s;
}

std::optional<double> ParseGradsTime(std::string_view text) {
  int hour = 0;
  int minute = 0;
  if (const std::size_t z = text.find_first_of("zZ"); z != std::string_view::npos) {
    const std::string_view clock = text.substr(0, z);
    text.remove_prefix(z + 1);
    const std::size_t colon = clock.find(':');
    const std::string_view hh = clock.substr(0, colon);
    if (hh.empty() || hh.size() > 2) return std::nullopt;
    const auto h = Digits(hh, 0, hh.size());
    if (!h) return std::nullopt;
    hour = *h;
    if (colon != std::string_view::npos) {
      const auto m = Digits(clock, colon + 1, 2);
      if (!m || clock.size() != colon + 3) return std::nullopt;
      minute = *m;
    }
  }
  std::size_t day_digits = 0;
  while (day_digits < text.size() && day_digits < 2 && IsDigit(text[day_digits])) ++day_digits;
  const auto day = Digits(text, 0, day_digits);
  if (day_digits == 0 || !day || text.size() != day_digits + 3 + 4) return std::nullopt;
  static constexpr std::array<std::string_view, 12> kMonths = {
      "jan", "feb", "mar", "apr", "may", "jun", "jul", "aug", "sep", "oct", "nov", "dec"};
  const std::array<char, 3> month_text = {Lower(text[day_digits]), Lower(text[day_digits + 1]),
                                          Lower(text[day_digits + 2])};
  int month = 0;
  for (std::size_t m = 0; m < kMonths.size(); ++m) {
    if (kMonths.at(m) == std::string_view(month_text.data(), month_text.size())) {
      month = static_cast<int>(m) + 1;
    }
  }
  const auto year = Digits(text, day_digits + 3, 4);
  if (month == 0 || !year) return std::nullopt;
  return DateTime(*year, month, *day, hour, minute);
}

std::optional<double> ReferenceTimeFromFileName(std::string_view file_name) {
  for (std::size_t at = 0; at + 8 <= file_name.size(); ++at) {
    if (at > 0 && IsDigit(file_name[at - 1])) continue;
    if (const auto found = DateAt(file_name, at)) return found;
  }
  return std::nullopt;
}

bool IsPlausibleCycleOrigin(double origin_unix_s, double first_time_unix_s) {
  const double age_s = first_time_unix_s - origin_unix_s;
  return age_s >= 0.0 && age_s <= kMaxCycleAgeSeconds;
}

ReferenceTime ReadReferenceTime(const NcFile& file, std::string_view file_name,
                                double first_time_unix_s) {
  // A date in the directories is not the file's.
  if (const std::size_t slash = file_name.find_last_of('/'); slash != std::string_view::npos) {
    file_name.remove_prefix(slash + 1);
  }
  const int n = file.NumVariables();
  for (int varid = 0; varid < n; ++varid) {
    if (file.TextAttribute(varid, "standard_name") !=
        std::optional<std::string>("forecast_reference_time")) {
      continue;
    }
    if (const auto t = FirstValueTime(file, varid)) {
      return Found(*t, ReferenceTimeSource::kCfVariable, "variable " + file.VariableName(varid));
    }
  }
  for (const char* name :
       {"forecast_reference_time", "reference_time", "analysis_time", "run_time"}) {
    if (const auto t = GlobalAttributeTime(file, name)) {
      return Found(*t, ReferenceTimeSource::kGlobalAttribute,
                   std::string("global attribute ") + name);
    }
  }
  std::vector<int> axes;
  for (int varid = 0; varid < n; ++varid) {
    if (IsTimeAxis(file, varid)) axes.push_back(varid);
  }
  for (const int varid : axes) {
    if (const auto grads = file.TextAttribute(varid, "grads_min")) {
      if (const auto t = ParseGradsTime(*grads)) {
        return Found(*t, ReferenceTimeSource::kGradsStart, file.VariableName(varid) + ":grads_min");
      }
    }
  }
  for (const int varid : axes) {
    const auto units = file.TextAttribute(varid, "units");
    if (!units) continue;
    const auto calendar = file.TextAttribute(varid, "calendar");
    const Result<CfTimeUnits> parsed =
        ParseCfTimeUnits(file.VariableName(varid), *units, calendar.value_or(""));
    if (parsed.ok() && IsPlausibleCycleOrigin(parsed->reference_unix_s, first_time_unix_s)) {
      return Found(parsed->reference_unix_s, ReferenceTimeSource::kTimeUnitsOrigin,
                   file.VariableName(varid) + ":units origin");
    }
  }
  if (const auto t = ReferenceTimeFromFileName(file_name)) {
    return Found(*t, ReferenceTimeSource::kFileName, "file name");
  }
  return {};
}

}  // namespace zermelo::core
