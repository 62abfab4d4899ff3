// The error model of the ETA spread: how one Monte Carlo member's ocean and glider differ from the
// forecast and the plan. Each member draws, from its own random stream:
//
//   speed through the water   V' = V (1 + e), e ~ normal(0, speed_error) or uniform(-f, f) with
//                             f = speed_error (speed_distribution); V' <= 0 cannot fly
//   current scale             c = current_scale + current_scale_sd z1, clamped at 0
//   current rotation          theta = rotation_deg + rotation_sd_deg z2 (counterclockwise)
//   forecast time offset      dt = time_offset_s + time_offset_sd_s z3: the member's ocean at time
//                             t is the forecast's at t + dt (held at the forecast's first or last
//                             time where t + dt falls outside it)
//   perturbation field        w'(x, t), a smooth random field (core/spread/random_modes.h) of RMS
//                             speed perturbation_mps, decorrelation length perturbation_length
//                             and decorrelation time perturbation_time (0: frozen in time)
//
// with z1, z2, z3 independent standard normals, and its current is
//   w_member(x, t) = c R(theta) w_forecast(x, t + dt) + w'(x, t).
// Lengths and times are the field's planar units (metres and seconds for forecasts; the defaults
// are chosen for forecasts and a glider at 0.3 m/s: give analytic fields their own).
// A member draws only what it needs: with every spread 0 and no perturbation field, each member
// is the forecast itself, flown at the plan's speed (the plan's own arrival, to rounding).
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

#include "core/common/status.h"

namespace zermelo::core {

enum class SpeedErrorDistribution { kNormal, kUniform };
std::string_view SpeedErrorDistributionName(SpeedErrorDistribution distribution);  // "normal"
std::optional<SpeedErrorDistribution> ParseSpeedErrorDistribution(std::string_view name);

struct EtaErrorModel {
  // Fraction of the speed through the water: the normal's standard deviation, or the uniform's
  // half-width. Gliders' flight models are off by a few percent (biofouling, ballasting).
  double speed_error = 0.05;
  SpeedErrorDistribution speed_distribution = SpeedErrorDistribution::kNormal;
  double current_scale = 1.0;     // the mean factor on the forecast's currents
  double current_scale_sd = 0.2;  // its standard deviation: models misjudge speeds by tens of %
  double rotation_deg = 0.0;      // the mean rotation of the forecast's currents, counterclockwise
  double rotation_sd_deg = 15.0;  // its standard deviation
  double time_offset_s = 0.0;     // the mean lead of reality over the forecast (s)
  double time_offset_sd_s = 3.0 * 3600.0;  // its standard deviation: eddies arrive hours off
  double perturbation_mps = 0.05;          // RMS speed of the random field (0: none)
  double perturbation_length = 20000.0;    // its decorrelation length (m): a mesoscale eddy
  double perturbation_time = 86400.0;      // its decorrelation time (s); 0 = frozen in time
  int perturbation_modes = 64;             // Fourier modes summed, in [1, 1024]

  // INVALID_ARGUMENT naming the field ("speed_error: must be finite and >= 0 (got -0.1)"):
  // negative or non-finite spreads, amplitudes and lengths, a non-finite mean, speed_error >= 1
  // with the uniform distribution (a member with no speed at all), a non-positive length with a
  // perturbation, a mode count out of range.
  Status Validate() const;
  // No member differs from the forecast and the plan's speed.
  bool IsZero() const;
};

}  // namespace zermelo::core
