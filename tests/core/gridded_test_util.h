// Helpers shared by the gridded-field tests: independent conversions of east/north velocities to
// a LocalFrame's axes, and central differences of a field.
#pragma once

#include <cstddef>
#include <limits>

#include "core/common/vec2.h"
#include "core/field/current_field.h"
#include "core/forecast/forecast_data.h"
#include "core/geo/local_frame.h"

namespace zermelo::core::test_util {

// The local-frame velocity of a current (east, north) m/s at ll, found independently of the
// field's velocity matrix: move a particle one second each way on the ellipsoid and difference
// its local positions.
inline Vec2 LocalVelocity(const LocalFrame& frame, const LonLat& ll, const Vec2& east_north) {
  const Vec2 metres_per_deg = MetresPerDegree(ll.lat_deg);
  const Vec2 step_deg(east_north.x() / metres_per_deg.x(), east_north.y() / metres_per_deg.y());
  const Vec2 ahead = frame.ToLocal({ll.lon_deg + step_deg.x(), ll.lat_deg + step_deg.y()});
  const Vec2 behind = frame.ToLocal({ll.lon_deg - step_deg.x(), ll.lat_deg - step_deg.y()});
  return 0.5 * (ahead - behind);
}

// Central differences of Velocity() in local metres, for checking the analytic gradient.
inline VelocityGradient NumericGradient(const CurrentField& field, const Vec2& p, double z,
                                        double t, double step_m) {
  const Vec2 dx =
      (field.Velocity(p + Vec2(step_m, 0.0), z, t) - field.Velocity(p - Vec2(step_m, 0.0), z, t)) /
      (2.0 * step_m);
  const Vec2 dy =
      (field.Velocity(p + Vec2(0.0, step_m), z, t) - field.Velocity(p - Vec2(0.0, step_m), z, t)) /
      (2.0 * step_m);
  return {dx.x(), dy.x(), dx.y(), dy.y()};
}

// Makes node (k, j, i) land at every time: mask 0 and NaN velocity, as the readers leave land.
inline void MakeLand(ForecastData& data, std::size_t k, std::size_t j, std::size_t i) {
  data.water_mask[data.MaskIndex(k, j, i)] = 0;
  for (std::size_t n = 0; n < data.n_time(); ++n) {
    data.u_mps[data.Index(n, k, j, i)] = std::numeric_limits<float>::quiet_NaN();
    data.v_mps[data.Index(n, k, j, i)] = std::numeric_limits<float>::quiet_NaN();
  }
}

}  // namespace zermelo::core::test_util
