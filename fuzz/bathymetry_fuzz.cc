// core::LoadBathymetryFromMemory (core/forecast/bathymetry.h): a sea-floor file as GEBCO ships it,
// read by the server's own code path (nc_open_mem with the metadata probe). Seeded with
// fuzz/corpus/bathymetry (classic and netCDF-4 files, heights and depths) and tests/data's CDL
// files as .nc. Properties of a loaded bathymetry, as bathymetry.h promises: the axes strictly
// increasing and finite, latitudes within -90..90, longitudes within -360..360 spanning at most
// 360 degrees; one value per (lat, lon), each NaN (no data) or a depth within +-kMaxSeaFloorM.
// A refused file is one non-OK status naming the file.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/forecast/bathymetry.h"
#include "core/forecast/sea_floor_variable.h"
#include "fuzz/fuzz_check.h"

namespace {

constexpr const char* kName = "fuzz.nc";

bool StrictlyIncreasing(const std::vector<double>& v) {
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i]) || (i > 0 && !(v[i] > v[i - 1]))) return false;
  }
  return v.size() >= 2;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const zermelo::core::Result<zermelo::core::Bathymetry> loaded =
      zermelo::core::LoadBathymetryFromMemory(kName, zermelo::fuzz::AsText(data, size));
  if (!loaded.ok()) {
    FUZZ_CHECK(loaded.status().code() != zermelo::core::StatusCode::kInternal,
               loaded.status().ToString());
    FUZZ_CHECK(loaded.status().message().starts_with(kName), loaded.status().message());
    return 0;
  }
  const zermelo::core::Bathymetry& b = *loaded;
  FUZZ_CHECK(StrictlyIncreasing(b.lat_deg), "lat_deg not strictly increasing");
  FUZZ_CHECK(b.lat_deg.front() >= -90.0 && b.lat_deg.back() <= 90.0, "lat_deg range");
  FUZZ_CHECK(StrictlyIncreasing(b.lon_deg), "lon_deg not strictly increasing");
  FUZZ_CHECK(b.lon_deg.front() >= -360.0 && b.lon_deg.back() <= 360.0, "lon_deg range");
  FUZZ_CHECK(b.lon_deg.back() - b.lon_deg.front() <= 360.0, "lon_deg spans more than 360");
  FUZZ_CHECK(b.depth_m.size() == b.n_lat() * b.n_lon(), "depth_m size");
  for (const float depth : b.depth_m) {
    FUZZ_CHECK(std::isnan(depth) || std::fabs(depth) <= zermelo::core::kMaxSeaFloorM,
               "depth outside +-kMaxSeaFloorM");
  }
  return 0;
}
