// The sea floor a forecast file carries: the variable, and its values on the forecast's grid.
//
// A file's bathymetry is the 2-D variable on the grid's horizontal dimensions whose
// standard_name is sea_floor_depth_below_sea_level (Arctic20's `h`), or, on a ROMS grid, `h` at
// the rho points (Nordic's, which has no standard_name). Depths are metres, positive down;
// packed values are unpacked and fill values become NaN. A depth deeper than kMaxSeaFloorM is
// corrupt (no ocean is) and refuses the file; a negative one (land above the sea) is kept as it
// is, which every minimum depth refuses.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "core/common/status.h"
#include "core/forecast/nc_file.h"

namespace zermelo::core {

// The deepest ocean is 10.9 km.
inline constexpr double kMaxSeaFloorM = 12000.0;

// The bathymetry variable on dimensions (y_dim, x_dim), if the file has one; `roms` also accepts
// a variable named "h" there.
std::optional<int> FindSeaFloorVariable(const NcFile& file, int y_dim, int x_dim, bool roms);

// The variable's values as floats, [row][column] in the forecast's order: row j, column i is the
// file's (row_source[j], col_source[i]). INVALID_ARGUMENT naming the file for a depth past
// kMaxSeaFloorM or a non-numeric variable.
Result<std::vector<float>> ReadSeaFloor(const NcFile& file, int varid,
                                        std::span<const std::size_t> row_source,
                                        std::span<const std::size_t> col_source);

// Checks depths read another way (ROMS sigma's h) against kMaxSeaFloorM, naming the variable.
Status CheckSeaFloorDepths(const NcFile& file, const char* variable,
                           std::span<const double> depths);

}  // namespace zermelo::core
