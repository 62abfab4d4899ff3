#include "core/forecast/forecast_data.h"

namespace zermelo::core {

std::size_t ForecastData::BytesHeld() const {
  const std::size_t axes =
      lon_deg.capacity() + lat_deg.capacity() + depth_m.capacity() + time_unix_s.capacity();
  return axes * sizeof(double) +
         (u_mps.capacity() + v_mps.capacity() + floor_depth_m.capacity()) * sizeof(float) +
         water_mask.capacity() * sizeof(std::uint8_t) + path.capacity() + u_variable.capacity() +
         v_variable.capacity();
}

}  // namespace zermelo::core
