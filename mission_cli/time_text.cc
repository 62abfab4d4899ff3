#include "mission_cli/time_text.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <system_error>

#include <google/protobuf/util/time_util.h>

namespace zermelo::mission_cli {
namespace {

std::string_view Trim(std::string_view text) {
  while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
  while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
  return text;
}

// The number at the front of `text`, advancing past it; nullopt if there is none.
std::optional<double> TakeNumber(std::string_view* text) {
  double value = 0.0;
  const char* first = text->data();
  const char* last = first + text->size();
  if (first != last && *first == '+') ++first;  // from_chars takes no '+'
  const auto [end, error] = std::from_chars(first, last, value);
  if (error != std::errc() || end == first || !std::isfinite(value)) return std::nullopt;
  text->remove_prefix(static_cast<std::size_t>(end - text->data()));
  return value;
}

std::optional<double> UnitSeconds(std::string_view unit) {
  if (unit == "d") return 86400.0;
  if (unit == "h") return 3600.0;
  if (unit == "min" || unit == "m") return 60.0;
  if (unit == "s") return 1.0;
  return std::nullopt;
}

}  // namespace

std::optional<double> ParseNumber(std::string_view text) {
  text = Trim(text);
  const std::optional<double> value = TakeNumber(&text);
  if (!value || !text.empty()) return std::nullopt;
  return value;
}

std::optional<google::protobuf::Timestamp> ParseRfc3339(std::string_view text) {
  google::protobuf::Timestamp time;
  if (!google::protobuf::util::TimeUtil::FromString(std::string(Trim(text)), &time)) {
    return std::nullopt;
  }
  return time;
}

std::string FormatRfc3339(const google::protobuf::Timestamp& time) {
  google::protobuf::Timestamp whole;
  whole.set_seconds(time.seconds() + (time.nanos() >= 500000000 ? 1 : 0));
  return google::protobuf::util::TimeUtil::ToString(whole);
}

std::optional<double> ParseDurationSeconds(std::string_view text) {
  text = Trim(text);
  if (text.empty()) return std::nullopt;
  if (const std::optional<double> plain = ParseNumber(text)) return plain;
  double total = 0.0;
  while (!text.empty()) {
    const std::optional<double> amount = TakeNumber(&text);
    if (!amount) return std::nullopt;
    std::size_t unit_length = 0;
    while (unit_length < text.size() && text[unit_length] >= 'a' && text[unit_length] <= 'z') {
      ++unit_length;
    }
    const std::optional<double> unit = UnitSeconds(text.substr(0, unit_length));
    if (!unit) return std::nullopt;
    total += *amount * *unit;
    text.remove_prefix(unit_length);
  }
  if (!std::isfinite(total)) return std::nullopt;
  return total;
}

std::string FormatTravelTime(double seconds) {
  if (!std::isfinite(seconds)) return "?";
  const std::string sign = seconds < 0.0 ? "-" : "";
  const double magnitude = std::fabs(seconds);
  if (magnitude >= 3600.0) {
    const auto minutes = static_cast<std::int64_t>(std::llround(magnitude / 60.0));
    const std::int64_t days = minutes / 1440;
    const std::int64_t hours = minutes / 60 % 24;
    const std::string tail = std::to_string(hours) + " h " + std::to_string(minutes % 60) + " min";
    return sign + (days > 0 ? std::to_string(days) + " d " + tail : tail);
  }
  const auto whole = static_cast<std::int64_t>(std::llround(magnitude));
  if (whole >= 60) {
    return sign + std::to_string(whole / 60) + " min " + std::to_string(whole % 60) + " s";
  }
  return sign + std::to_string(whole) + " s";
}

double ToSeconds(const google::protobuf::Duration& duration) {
  return static_cast<double>(duration.seconds()) + 1e-9 * static_cast<double>(duration.nanos());
}

google::protobuf::Duration ToDuration(double seconds) {
  google::protobuf::Duration duration;
  const auto nanos = static_cast<std::int64_t>(std::llround(seconds * 1e9));
  duration.set_seconds(nanos / 1000000000);
  duration.set_nanos(static_cast<std::int32_t>(nanos % 1000000000));
  return duration;
}

std::string FormatFieldTime(double field_time) {
  std::array<char, 32> buffer{};
  const int written = std::snprintf(buffer.data(), buffer.size(), "%.4f", field_time);
  return {buffer.data(), static_cast<std::size_t>(written)};
}

}  // namespace zermelo::mission_cli
