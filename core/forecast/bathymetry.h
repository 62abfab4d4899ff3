// Bathymetry: a separate sea-floor file as GEBCO ships it, read once and validated.
//
// The file: 1-D latitude and longitude coordinates (named lat/latitude and lon/longitude, or with
// standard_name latitude/longitude), and on (lat, lon) either a height positive up (`elevation`,
// GEBCO's int16, or standard_name height_above_mean_sea_level / altitude: negative below the sea)
// or a depth positive down (standard_name sea_floor_depth_below_sea_level). Metres; packed values
// are unpacked, _FillValue / missing_value become "no data" (NaN). Either way it is stored here as
// depth positive down, so land (elevation >= 0) is a depth <= 0, which every positive minimum depth
// refuses.
//
// Checks, each an error naming the file, the variable and the reason: the coordinates 1-D, at
// least 2 points, finite, strictly increasing (south to north, west to east: a descending axis is
// refused, not flipped, so the reader never guesses), latitudes within -90..90, longitudes within
// -360..360 spanning at most 360 degrees; the depth variable numeric, 2-D on exactly (lat, lon);
// every value finite (a NaN that is not the declared fill is corrupt), its depth within
// +-kMaxSeaFloorM (no ocean is deeper, no mountain that high); at most kMaxBathymetryCells
// values, refused from the header before anything is allocated. The file is read as the forecasts
// are (file_bytes.h, then nc_open_mem with the metadata probe: a hostile file cannot crash or hang
// the process). Load time only (netCDF-C); the result is immutable and safe to share.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/status.h"

namespace zermelo::core {

// 64 M values (256 MB as floats): GEBCO's 15-arc-second grid over 40 x 40 degrees. A whole-globe
// GEBCO file (3.7 G values) must be cut to the missions' region first (gdal_translate, ncks).
inline constexpr std::size_t kMaxBathymetryCells = std::size_t{64} << 20;

struct Bathymetry {
  std::string path;      // how messages name the file
  std::string variable;  // the variable read, and whether it was a height (positive up)
  bool positive_up = true;
  std::vector<double> lat_deg;  // strictly increasing
  std::vector<double> lon_deg;  // strictly increasing, spanning at most 360
  std::vector<float> depth_m;   // [lat][lon], positive down; NaN: no data

  std::size_t n_lat() const { return lat_deg.size(); }
  std::size_t n_lon() const { return lon_deg.size(); }
  // "lon 12..16, lat 66..68", for messages.
  std::string Extent() const;
};

// The bathymetry in `path`, named `name` in messages (empty: the path). Errors: NOT_FOUND (no
// such file), INVALID_ARGUMENT (not netCDF, or a check above), RESOURCE_EXHAUSTED (the file
// larger than max_bytes, 0: no bound; more than kMaxBathymetryCells values; memory ran out).
Result<Bathymetry> LoadBathymetry(const std::string& path, const std::string& name = {},
                                  std::size_t max_bytes = 0);
// The same over a netCDF file's bytes in memory, named `name` (the tests' and a fuzz target's
// way in, through the same code path).
Result<Bathymetry> LoadBathymetryFromMemory(const std::string& name, std::string_view bytes);

}  // namespace zermelo::core
