#include "server/forecast_description.h"

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <variant>

#include "server/result_conversion.h"

namespace zermelo::server {
namespace {

void SetArea(const std::vector<double>& lon, const std::vector<double>& lat, v1::Area* area) {
  const auto [west, east] = std::minmax_element(lon.begin(), lon.end());
  const auto [south, north] = std::minmax_element(lat.begin(), lat.end());
  if (west == lon.end() || south == lat.end()) return;
  area->set_west_deg(*west);
  area->set_east_deg(*east);
  area->set_south_deg(*south);
  area->set_north_deg(*north);
}

template <typename Data>
void DescribeGrid(const Data& data, v1::Forecast* out) {
  SetArea(data.lon_deg, data.lat_deg, out->mutable_area());
  out->add_variables(data.u_variable);
  out->add_variables(data.v_variable);
  for (const double depth : data.depth_m) out->add_depth_levels_m(depth);
  out->set_time_steps(static_cast<int>(data.time_unix_s.size()));
  if (!data.time_unix_s.empty()) {
    SetTime(data.time_unix_s.front(), false, out->mutable_first_time());
    SetTime(data.time_unix_s.back(), false, out->mutable_last_time());
  }
}

}  // namespace

void DescribeLoaded(const CachedForecast& forecast, v1::Forecast* out) {
  out->set_id(forecast.id);
  out->set_source_file(forecast.file_name);
  out->set_loaded(true);
  out->set_bytes_in_memory(forecast.bytes);
  ToProtoCycle(forecast.reference, forecast.file, out->mutable_cycle());
  std::visit(
      [&](const auto& data) {
        using Data = std::decay_t<decltype(*data)>;
        DescribeGrid(*data, out);
        if constexpr (std::is_same_v<Data, core::ForecastData>) {
          out->set_kind(v1::FORECAST_KIND_REGULAR);
          out->set_grid_columns(static_cast<int>(data->n_lon()));
          out->set_grid_rows(static_cast<int>(data->n_lat()));
        } else {
          out->set_kind(v1::FORECAST_KIND_CURVILINEAR);
          out->set_grid_columns(static_cast<int>(data->n_x));
          out->set_grid_rows(static_cast<int>(data->n_y));
        }
      },
      forecast.grid);
  out->set_description(forecast.file_name + ": " + std::to_string(out->grid_columns()) + " x " +
                       std::to_string(out->grid_rows()) + " cells, " +
                       std::to_string(out->depth_levels_m_size()) + " levels, " +
                       std::to_string(out->time_steps()) + " time steps");
}

void DescribeBuiltin(const BuiltinField& builtin, v1::Forecast* out) {
  out->set_id(builtin.id);
  out->set_kind(v1::FORECAST_KIND_ANALYTIC);
  out->set_loaded(true);
  const core::Box domain = builtin.field->Domain();
  out->mutable_area()->set_west_deg(domain.min.x());
  out->mutable_area()->set_east_deg(domain.max.x());
  out->mutable_area()->set_south_deg(domain.min.y());
  out->mutable_area()->set_north_deg(domain.max.y());
  const core::TimeWindow span = builtin.field->Span();
  if (std::isfinite(span.begin)) SetTime(span.begin, true, out->mutable_first_time());
  if (std::isfinite(span.end)) SetTime(span.end, true, out->mutable_last_time());
  out->add_depth_levels_m(0.0);
  out->set_description(builtin.description);
}

void DescribeLoadable(const CatalogEntry& entry, v1::Forecast* out) {
  out->set_id(entry.id);
  out->set_source_file(entry.file_name);
  out->set_loaded(false);
  out->set_description(entry.file_name + " (not loaded)");
}

}  // namespace zermelo::server
