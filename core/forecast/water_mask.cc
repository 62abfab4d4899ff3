#include "core/forecast/water_mask.h"

#include <cmath>
#include <limits>

namespace zermelo::core {

std::vector<std::uint8_t> MaskLandAtAnyTime(std::vector<float>& u, std::vector<float>& v,
                                            std::size_t cells_per_time) {
  std::vector<std::uint8_t> water(cells_per_time, 1);
  for (std::size_t n = 0; n < u.size(); ++n) {
    if (std::isnan(u[n]) || std::isnan(v[n])) water[n % cells_per_time] = 0;
  }
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t n = 0; n < u.size(); ++n) {
    if (water[n % cells_per_time] == 0) u[n] = v[n] = nan;
  }
  return water;
}

}  // namespace zermelo::core
