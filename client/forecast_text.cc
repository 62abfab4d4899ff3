#include "client/forecast_text.h"

#include <cmath>
#include <optional>
#include <vector>

#include "client/plan_table.h"
#include "client/shown_text.h"
#include "client/text_table.h"
#include "client/time_text.h"
#include "core/common/format.h"

namespace zermelo::client {
namespace {

namespace v1 = zermelo::v1;

constexpr double kBytesPerMb = 1024.0 * 1024.0;

std::string Area(const v1::Forecast& forecast) {
  if (!forecast.has_area()) return "-";
  const v1::Area& a = forecast.area();
  return core::FormatFixed(a.west_deg(), 2) + ".." + core::FormatFixed(a.east_deg(), 2) + " x " +
         core::FormatFixed(a.south_deg(), 2) + ".." + core::FormatFixed(a.north_deg(), 2);
}

std::string Span(const v1::Forecast& forecast) {
  if (!forecast.has_first_time()) return "-";
  const std::string last = forecast.has_last_time() ? FormatTime(forecast.last_time()) : "...";
  std::string text = FormatTime(forecast.first_time()) + " .. " + last;
  if (forecast.time_steps() > 0) text += " (" + std::to_string(forecast.time_steps()) + " steps)";
  return text;
}

std::string Depths(const v1::Forecast& forecast) {
  const int count = forecast.depth_levels_m_size();
  if (count == 0) return "-";
  if (count == 1) return core::FormatFixed(forecast.depth_levels_m(0), 0) + " m";
  return std::to_string(count) + " (" + core::FormatFixed(forecast.depth_levels_m(0), 0) + ".." +
         core::FormatFixed(forecast.depth_levels_m(count - 1), 0) + " m)";
}

}  // namespace

std::string KindName(v1::ForecastKind kind) {
  switch (kind) {
    case v1::FORECAST_KIND_REGULAR:
      return "REGULAR";
    case v1::FORECAST_KIND_CURVILINEAR:
      return "CURVILINEAR";
    case v1::FORECAST_KIND_ANALYTIC:
      return "ANALYTIC";
    default:
      return "file";  // not loaded yet: the kind is known once the server has read it
  }
}

std::string FormatForecastList(const v1::ListForecastsResponse& response, TableForm form,
                               double now_unix_s) {
  std::vector<std::vector<std::string>> rows;
  for (const v1::Forecast& f : response.forecasts()) {
    // A forecast not loaded yet has no cycle to show: blank, not "unknown".
    const bool known = f.has_cycle();
    const std::optional<double> age = CycleAgeSeconds(f.cycle(), now_unix_s);
    rows.push_back({f.id(), KindName(f.kind()), f.loaded() ? "yes" : "no", Area(f), Span(f),
                    known ? FormatReferenceTime(f.cycle()) : "", age ? FormatAge(*age) : "",
                    Depths(f),
                    core::FormatFixed(static_cast<double>(f.bytes_in_memory()) / kBytesPerMb, 1)});
  }
  std::string text =
      FormatTable({"id", "kind", "loaded", "area (W..E x S..N)", "time span", "cycle (UTC)", "age",
                   "depth levels", "MB"},
                  rows, {false, false, false, false, false, false, true, false, true}, form);
  if (form == TableForm::kCsv) return text;
  text += "cache " +
          core::FormatFixed(static_cast<double>(response.cache_bytes_used()) / kBytesPerMb, 1) +
          " of " +
          core::FormatFixed(static_cast<double>(response.cache_bytes_limit()) / kBytesPerMb, 1) +
          " MB used\n";
  return text;
}

std::string FormatLoadResult(const v1::LoadForecastResponse& response) {
  const double seconds = ToSeconds(response.load_time());
  std::string text =
      "loaded " + Shown(response.forecast().id()) + ": " + Shown(response.forecast().description());
  text += seconds > 0.0 ? " in " + core::FormatFixed(seconds, 1) + " s\n" : " (already loaded)\n";
  if (!response.evicted().empty()) {
    text += "evicted:";
    for (const std::string& id : response.evicted()) text += " " + Shown(id);
    text += "\n";
  }
  return text;
}

std::string FormatSamples(const v1::SampleCurrentsResponse& response, TableForm form) {
  std::vector<std::vector<std::string>> rows;
  bool analytic = false;
  for (const v1::CurrentSample& sample : response.samples()) {
    std::vector<std::string> row;
    if (sample.point().has_frame()) {
      analytic = true;
      row = {core::FormatFixed(sample.point().frame().x(), 4),
             core::FormatFixed(sample.point().frame().y(), 4)};
    } else {
      row = {core::FormatFixed(sample.point().geo().lon_deg(), 5),
             core::FormatFixed(sample.point().geo().lat_deg(), 5)};
    }
    if (!sample.valid()) {
      row.insert(row.end(), {"-", "-", "-", "-", "no current (land, off the grid or time)"});
    } else {
      const double east = sample.east_mps();
      const double north = sample.north_mps();
      double direction = std::atan2(east, north) * 180.0 / 3.14159265358979323846;
      if (direction < 0.0) direction += 360.0;
      row.insert(row.end(), {core::FormatFixed(east, 3), core::FormatFixed(north, 3),
                             core::FormatFixed(std::hypot(east, north), 3),
                             core::FormatFixed(direction, 0), ""});
    }
    rows.push_back(std::move(row));
  }
  const std::string unit = analytic ? "" : " m/s";
  return FormatTable({analytic ? "x" : "lon", analytic ? "y" : "lat", "east" + unit, "north" + unit,
                      "speed" + unit, "toward T", ""},
                     rows, {true, true, true, true, true, true}, form);
}

}  // namespace zermelo::client
