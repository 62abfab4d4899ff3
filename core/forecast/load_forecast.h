// A forecast file of either grid kind, loaded by the reader that fits it.
//
// Regular lon/lat grids load as ForecastData (netcdf_reader.h), curvilinear and projected ones as
// CurvilinearForecastData (curvilinear_reader.h); LoadForecast tries the first and, when the file
// says it is curvilinear (FAILED_PRECONDITION), the second. The same load-time rules hold:
// netCDF-C is not thread-safe, so call this from one thread at a time.
#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/common/status.h"
#include "core/forecast/curvilinear_forecast_data.h"
#include "core/forecast/dive_profile.h"
#include "core/forecast/forecast_data.h"
#include "core/forecast/netcdf_reader.h"

namespace zermelo::core {

using ForecastGrid = std::variant<std::shared_ptr<const ForecastData>,
                                  std::shared_ptr<const CurvilinearForecastData>>;

// Errors as the readers give them, naming the file. The file is read whole into memory once
// (file_bytes.h: refused before reading when it is larger than options.max_bytes; UNAVAILABLE when
// it changed while it was read) and parsed from there, so a file truncated or rewritten during
// the load cannot crash or mislead the readers. Peak memory: the file plus the decoded arrays.
Result<ForecastGrid> LoadForecast(const std::string& path, const ReadOptions& options = {});
// The same over a netCDF file's bytes in memory (nc_open_mem, read in place: they are not
// copied), named `name` as a path would be: LoadForecast's and the fuzz target's (fuzz/) way in,
// through the readers' one code path.
Result<ForecastGrid> LoadForecastFromMemory(const std::string& name, std::string_view bytes,
                                            const ReadOptions& options = {});

// The forecast averaged over the dive band (dive_profile.h), of the same grid kind; a non-empty
// `floor_depth_m` is the sea floor used in place of the file's own.
Result<ForecastGrid> AverageOverDiveBand(const ForecastGrid& grid, const DiveProfile& profile,
                                         std::span<const float> floor_depth_m = {});

// The depth levels and time steps, whatever the grid kind.
const std::vector<double>& DepthLevels(const ForecastGrid& grid);
const std::vector<double>& TimeSteps(const ForecastGrid& grid);
std::size_t BytesHeld(const ForecastGrid& grid);
bool IsCurvilinear(const ForecastGrid& grid);

}  // namespace zermelo::core
