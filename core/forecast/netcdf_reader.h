// Loading ocean-current forecasts from netCDF (CF) files into ForecastData.
//
// ReadForecast reads regular lon/lat grids (e.g. HYCOM/RTOFS, CMEMS/NEMO) with velocities already
// east/north. Curvilinear (ROMS) and projected grids are detected and rejected with
// FAILED_PRECONDITION: load those with ReadCurvilinearForecast (curvilinear_reader.h), which
// returns a CurvilinearForecastData (2-D cell positions, velocities rotated to east/north).
// netCDF-C is not thread-safe: call ReadForecast at load time only, never from request threads, and
// never from two threads at once.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "core/common/status.h"
#include "core/forecast/forecast_data.h"

namespace zermelo::core {

struct ReadOptions {
  // Names of the eastward and northward velocity variables; empty finds them by CF
  // standard_name, then by known model names. Set both or neither.
  std::string u_variable;
  std::string v_variable;
  // How messages and ForecastData::path name the file; empty: the path. A server passes the file
  // name, so that no message shows where its files live.
  std::string source_name;
  // Refuse, from the header and before reading the data, a forecast whose decoded arrays would
  // hold more than this many bytes (RESOURCE_EXHAUSTED); 0: no bound. A server passes its cache
  // bound. LoadForecast also refuses a file larger than this before reading it (it holds the
  // whole file in memory while it parses it).
  std::size_t max_bytes = 0;
};

// Reads the whole forecast in `path` through netCDF-C's own file access: for files nobody
// changes meanwhile (a file truncated or rewritten in place during the read can crash netCDF-C or
// HDF5; LoadForecast reads the bytes once and parses them from memory). Unpacks
// scale_factor/add_offset, turns _FillValue, missing_value, out-of-valid-range and NaN cells into
// land (water_mask 0, velocity NaN), normalises longitudes to -180..180 and depths to metres
// positive down. Errors name the file: NOT_FOUND (no such file, or no velocity variables),
// INVALID_ARGUMENT (not netCDF, truncated, mismatched dimensions, bad axes, a dimension longer than
// kMaxAxisPoints), RESOURCE_EXHAUSTED (more than max_bytes decoded, or memory ran out),
// FAILED_PRECONDITION (curvilinear, projected or grid-relative data: use
// ReadCurvilinearForecast).
Result<ForecastData> ReadForecast(const std::string& path, const ReadOptions& options = {});

// The same over a netCDF file's bytes in memory (nc_open_mem), named `name` in messages and in
// ForecastData::path: one code path for files and memory, so the fuzz target (fuzz/) reads as
// the server does.
Result<ForecastData> ReadForecastFromMemory(const std::string& name, std::string_view bytes,
                                            const ReadOptions& options = {});

}  // namespace zermelo::core
