#include "client/cycle_text.h"

#include <chrono>
#include <cmath>
#include <cstdint>
#include <string>

#include <google/protobuf/util/time_util.h>

#include "client/shown_text.h"
#include "client/time_text.h"

namespace zermelo::client {
namespace {

double Seconds(const google::protobuf::Timestamp& time) {
  return static_cast<double>(time.seconds()) + static_cast<double>(time.nanos()) * 1e-9;
}

}  // namespace

std::string FormatAge(double age_s) {
  if (!std::isfinite(age_s)) return "unknown";
  if (age_s < 0.0) return "in " + FormatAge(-age_s);
  const auto minutes = static_cast<std::int64_t>(age_s / 60.0);
  if (minutes < 1) return "<1min";
  const std::int64_t days = minutes / 1440;
  const std::int64_t hours = (minutes % 1440) / 60;
  if (days > 0) return std::to_string(days) + "d " + std::to_string(hours) + "h";
  if (hours > 0) return std::to_string(hours) + "h " + std::to_string(minutes % 60) + "min";
  return std::to_string(minutes) + "min";
}

std::string FormatReferenceTime(const v1::ForecastCycle& cycle) {
  return cycle.has_reference_time() ? FormatRfc3339(cycle.reference_time()) : "unknown";
}

std::optional<double> CycleAgeSeconds(const v1::ForecastCycle& cycle, double now_unix_s) {
  if (!cycle.has_reference_time()) return std::nullopt;
  return now_unix_s - Seconds(cycle.reference_time());
}

std::string FormatCycleLine(const v1::ForecastCycle& cycle) {
  if (!cycle.has_reference_time()) {
    return "forecast cycle: unknown (nothing in the file or its name says)\n";
  }
  return "forecast cycle: " + FormatReferenceTime(cycle) + " (" + Shown(cycle.source_detail()) +
         ")\n";
}

void AddCycleAges(nlohmann::json& forecast_list, double now_unix_s) {
  if (!forecast_list.contains("forecasts")) return;
  for (nlohmann::json& forecast : forecast_list["forecasts"]) {
    if (!forecast.contains("cycle") || !forecast["cycle"].contains("reference_time")) continue;
    const auto reference = ParseRfc3339(forecast["cycle"]["reference_time"].get<std::string>());
    if (!reference) continue;
    const double age_s = now_unix_s - Seconds(*reference);
    forecast["cycle"]["age_s"] = age_s;
    forecast["cycle"]["age"] = FormatAge(age_s);
  }
}

double NowUnixSeconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

}  // namespace zermelo::client
