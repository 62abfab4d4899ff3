// The land mask of a forecast, shared by the regular and curvilinear readers. Load time only.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace zermelo::core {

// Water where both components have data at every time step; NaN in both components elsewhere, so
// no interpolant can read a land value as a current. u and v are time-major with
// `cells_per_time` (depth * rows * columns) values per step; returns one flag per cell.
std::vector<std::uint8_t> MaskLandAtAnyTime(std::vector<float>& u, std::vector<float>& v,
                                            std::size_t cells_per_time);

}  // namespace zermelo::core
