// A smooth random current: a sum of random Fourier modes (the spectral method of Shinozuka and
// Deodatis) that approximates a stationary Gaussian field with Gaussian covariance,
//   E[w_i(x, t) w_i(x + r, t + s)] = (A^2 / 2) exp(-|r|^2 / (2 L^2)) exp(-s^2 / (2 T^2))
// for each component i (so E|w|^2 = A^2: A is the RMS speed), and no correlation between the
// components. Each of the M modes is
//   w_m(x, t) = A sqrt(2 / M) a_m cos(k_m . x + omega_m t + phi_m),
// with a_m's two components normal(0, 1/2), the wave vector k_m normal(0, I / L^2) (the Gaussian
// covariance's spectrum), omega_m normal(0, 1 / T^2) (0 when T is 0: frozen in time) and the
// phase phi_m uniform on [0, 2 pi). The field is smooth (every derivative exists), so a
// Runge-Kutta step keeps its order in it. Immutable once drawn; thread-safe.
#pragma once

#include <random>
#include <vector>

#include "core/common/vec2.h"
#include "core/field/current_field.h"

namespace zermelo::core {

class RandomModes {
 public:
  RandomModes() = default;  // no modes: zero everywhere
  // amplitude >= 0 (m/s), length > 0 and time >= 0 in the field's units, modes >= 1.
  static RandomModes Draw(double amplitude, double length, double time, int modes,
                          std::mt19937_64& rng);

  Vec2 Velocity(const Vec2& p, double t) const;
  CurrentSample VelocityAndGradient(const Vec2& p, double t) const;
  // max |w| anywhere, at any time: the sum of the modes' amplitudes.
  double SpeedBound() const { return bound_; }
  bool empty() const { return modes_.empty(); }

 private:
  struct Mode {
    Vec2 amplitude;  // A sqrt(2 / M) a_m
    Vec2 wave;       // k_m
    double omega = 0.0;
    double phase = 0.0;
  };
  std::vector<Mode> modes_;
  double bound_ = 0.0;
};

}  // namespace zermelo::core
