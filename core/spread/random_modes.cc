#include "core/spread/random_modes.h"

#include <cmath>
#include <numbers>

namespace zermelo::core {

RandomModes RandomModes::Draw(double amplitude, double length, double time, int modes,
                              std::mt19937_64& rng) {
  RandomModes out;
  if (!(amplitude > 0.0) || modes < 1) return out;
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double weight = amplitude * std::sqrt(2.0 / modes);
  out.modes_.reserve(static_cast<std::size_t>(modes));
  for (int m = 0; m < modes; ++m) {
    Mode mode;
    // Drawn in a fixed order whatever the parameters, so that one seed gives the same field
    // shape at every amplitude (the spread then grows with the amplitude member by member).
    const double ax = normal(rng);
    const double ay = normal(rng);
    const double kx = normal(rng);
    const double ky = normal(rng);
    const double w = normal(rng);
    mode.amplitude = weight * std::numbers::sqrt2 / 2.0 * Vec2(ax, ay);
    mode.wave = Vec2(kx, ky) / length;
    mode.omega = time > 0.0 ? w / time : 0.0;
    mode.phase = 2.0 * std::numbers::pi * unit(rng);
    out.bound_ += mode.amplitude.norm();
    out.modes_.push_back(mode);
  }
  return out;
}

Vec2 RandomModes::Velocity(const Vec2& p, double t) const {
  Vec2 sum = Vec2::Zero();
  for (const Mode& m : modes_) sum += m.amplitude * std::cos(m.wave.dot(p) + m.omega * t + m.phase);
  return sum;
}

CurrentSample RandomModes::VelocityAndGradient(const Vec2& p, double t) const {
  CurrentSample out;
  for (const Mode& m : modes_) {
    const double arg = m.wave.dot(p) + m.omega * t + m.phase;
    const double c = std::cos(arg);
    const double s = std::sin(arg);
    out.velocity += m.amplitude * c;
    out.gradient.u_x -= m.amplitude.x() * m.wave.x() * s;
    out.gradient.u_y -= m.amplitude.x() * m.wave.y() * s;
    out.gradient.v_x -= m.amplitude.y() * m.wave.x() * s;
    out.gradient.v_y -= m.amplitude.y() * m.wave.y() * s;
  }
  return out;
}

}  // namespace zermelo::core
