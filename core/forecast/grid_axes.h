// The axes of a velocity variable on a regular lon/lat grid: which dimension is which (by CF
// standard_name, units, axis attribute or conventional name), their values in SI/Unix units, and
// the reordering that makes each axis increasing. Internal to core/forecast; load time only.
#pragma once

#include <cstddef>
#include <vector>

#include "core/common/status.h"
#include "core/forecast/nc_file.h"

namespace zermelo::core {

// values[i] is the file's value at index source[i] (converted), strictly increasing in i.
struct OrderedAxis {
  std::vector<double> values;
  std::vector<std::size_t> source;
};

struct GridAxes {
  OrderedAxis lon_deg;  // normalised to -180..180
  OrderedAxis lat_deg;
  OrderedAxis depth_m;  // positive down; {0} when the variable has no depth dimension
  OrderedAxis time_unix_s;
  bool has_depth = false;
  std::vector<int> dims;  // the variable's dimension ids: time, [depth], lat, lon
};

// Reads the axes of variable `varid`, which must be (time, [depth], lat, lon) on 1-D
// coordinates. FAILED_PRECONDITION for curvilinear or projected grids (not supported yet);
// INVALID_ARGUMENT naming the file for other layouts, bad units or non-monotonic axes.
Result<GridAxes> ReadGridAxes(const NcFile& file, int varid);

// The window forecast times must lie in: 1900-01-01T00:00:00Z (inclusive) to
// 2200-01-01T00:00:00Z (exclusive), in Unix seconds.
inline constexpr double kEarliestForecastUnixS = -2208988800.0;
inline constexpr double kLatestForecastUnixS = 7258118400.0;

// The axis of dimension `dimid` from its 1-D coordinate variable (which must exist): time in
// Unix seconds (CF units; INVALID_ARGUMENT naming the variable for a time outside the window
// above), or depth in metres positive down. INVALID_ARGUMENT naming the file.
Result<OrderedAxis> ReadTimeAxis(const NcFile& file, int dimid);
Result<OrderedAxis> ReadDepthAxis(const NcFile& file, int dimid);

}  // namespace zermelo::core
