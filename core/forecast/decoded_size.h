// What a forecast will cost in memory, from its header alone: checked before reading the data, so
// that a small file declaring a huge grid is refused before the reader allocates for it.
// Internal to core/forecast; load time only.
#pragma once

#include <cstddef>
#include <optional>

#include "core/common/status.h"
#include "core/forecast/nc_file.h"

namespace zermelo::core {

// No dimension of a velocity variable may be longer than this: a 1/100 degree global grid has
// 36000 longitudes, and hourly steps for 20 years are 175320. Longer ones are not forecasts a
// glider planner can use, and their axes alone would cost megabytes before any other check.
inline constexpr std::size_t kMaxAxisPoints = 200000;

// The decoded forecast's shape: time steps, depth levels and (y, x) cells.
struct GridShape {
  std::size_t n_time = 1;
  std::size_t n_depth = 1;
  std::size_t n_y = 1;
  std::size_t n_x = 1;
  bool curvilinear = false;  // 2-D cell positions: a longitude and a latitude per cell
};

// The bytes the loaded forecast holds (its BytesHeld, without the names): u and v as float per
// point, a water mask byte per (level, cell), a double per axis value (per cell for curvilinear
// positions). nullopt when that does not fit in size_t.
std::optional<std::size_t> DecodedBytes(const GridShape& shape);

// INVALID_ARGUMENT naming the file, the variable and the dimension when a dimension of `varid`
// is longer than kMaxAxisPoints. Reads only the header.
Status CheckAxisLengths(const NcFile& file, int varid);

// RESOURCE_EXHAUSTED naming the file, the shape and both sizes when the decoded forecast would
// hold more than max_bytes (0: no bound) or more than size_t can count.
Status CheckDecodedBytes(const NcFile& file, const GridShape& shape, std::size_t max_bytes);

}  // namespace zermelo::core
