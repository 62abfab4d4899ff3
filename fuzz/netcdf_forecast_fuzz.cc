// core::LoadForecastFromMemory (core/forecast/load_forecast.h): a netCDF forecast file, read by the
// server's own code path (nc_open_mem instead of nc_open; the regular reader, then the curvilinear
// one). Seeded at run time with the real forecasts and tests/data's files (scripts/fuzz.sh).
// Properties of a loaded forecast, as forecast_data.h and curvilinear_forecast_data.h promise:
// the arrays match the axes, lon/lat/depth/time are finite and ordered, longitudes within
// -180..180, water cells hold finite velocities at every step and land cells NaN; BytesHeld
// counts at least the arrays. A refused file is one non-OK status naming the file.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "core/forecast/load_forecast.h"
#include "fuzz/fuzz_check.h"

namespace {

using zermelo::core::CurvilinearForecastData;
using zermelo::core::ForecastData;

constexpr const char* kName = "fuzz.nc";

bool StrictlyIncreasing(const std::vector<double>& v) {
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i]) || (i > 0 && !(v[i] > v[i - 1]))) return false;
  }
  return !v.empty();
}

// u, v and the mask agree: water has data at every step, land has none.
template <typename Data>
void CheckVelocities(const Data& data, std::size_t cells_per_level) {
  const std::size_t per_step = data.n_depth() * cells_per_level;
  FUZZ_CHECK(data.water_mask.size() == per_step, "mask size");
  FUZZ_CHECK(data.u_mps.size() == data.n_time() * per_step, "u size");
  FUZZ_CHECK(data.v_mps.size() == data.u_mps.size(), "v size");
  for (std::size_t t = 0; t < data.n_time(); ++t) {
    for (std::size_t c = 0; c < per_step; ++c) {
      const float u = data.u_mps[t * per_step + c];
      const float v = data.v_mps[t * per_step + c];
      if (data.water_mask[c] != 0) {
        FUZZ_CHECK(std::isfinite(u) && std::isfinite(v), "water cell without finite velocity");
      } else {
        FUZZ_CHECK(std::isnan(u) && std::isnan(v), "land cell with a velocity");
      }
    }
  }
  const std::size_t arrays = 2 * data.u_mps.size() * sizeof(float) + data.water_mask.size();
  FUZZ_CHECK(data.BytesHeld() >= arrays, "BytesHeld below the arrays' size");
}

void Check(const ForecastData& data) {
  FUZZ_CHECK(StrictlyIncreasing(data.lon_deg), "lon_deg not strictly increasing");
  FUZZ_CHECK(data.lon_deg.front() >= -180.0 && data.lon_deg.back() <= 180.0, "lon_deg range");
  FUZZ_CHECK(StrictlyIncreasing(data.lat_deg), "lat_deg not strictly increasing");
  FUZZ_CHECK(StrictlyIncreasing(data.depth_m), "depth_m not increasing");
  FUZZ_CHECK(StrictlyIncreasing(data.time_unix_s), "time_unix_s not strictly increasing");
  CheckVelocities(data, data.n_lat() * data.n_lon());
}

void Check(const CurvilinearForecastData& data) {
  const std::size_t cells = data.n_x * data.n_y;
  FUZZ_CHECK(cells > 0, "no cells");
  FUZZ_CHECK(data.lon_deg.size() == cells && data.lat_deg.size() == cells, "lon/lat size");
  for (std::size_t c = 0; c < cells; ++c) {
    FUZZ_CHECK(std::isfinite(data.lon_deg[c]) && std::fabs(data.lon_deg[c]) <= 180.0, "lon_deg");
    FUZZ_CHECK(std::isfinite(data.lat_deg[c]) && std::fabs(data.lat_deg[c]) <= 90.0, "lat_deg");
  }
  FUZZ_CHECK(StrictlyIncreasing(data.depth_m), "depth_m not increasing");
  FUZZ_CHECK(StrictlyIncreasing(data.time_unix_s), "time_unix_s not strictly increasing");
  CheckVelocities(data, cells);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes = zermelo::fuzz::AsText(data, size);
  const zermelo::core::Result<zermelo::core::ForecastGrid> grid =
      zermelo::core::LoadForecastFromMemory(kName, bytes);
  if (!grid.ok()) {
    FUZZ_CHECK(grid.status().code() != zermelo::core::StatusCode::kInternal,
               grid.status().ToString());
    FUZZ_CHECK(grid.status().message().starts_with(kName), grid.status().message());
    return 0;
  }
  std::visit([](const auto& loaded) { Check(*loaded); }, *grid);
  return 0;
}
