#include "core/spread/member_errors.h"

#include <algorithm>
#include <numbers>
#include <random>

namespace zermelo::core {

MemberErrors DrawMemberErrors(const EtaErrorModel& model, std::uint64_t seed, int member) {
  // seed_seq mixes every word into the whole state: neighbouring seeds and members give
  // unrelated streams.
  std::seed_seq words{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                      static_cast<std::uint32_t>(member), 0x5eedU};
  std::mt19937_64 rng(words);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  // Always the same draws in the same order, so a member's stream does not depend on the model.
  const double z_speed = normal(rng);
  const double u_speed = unit(rng);
  const double z_scale = normal(rng);
  const double z_rotation = normal(rng);
  const double z_offset = normal(rng);

  MemberErrors out;
  const double e = model.speed_distribution == SpeedErrorDistribution::kUniform
                       ? model.speed_error * (2.0 * u_speed - 1.0)
                       : model.speed_error * z_speed;
  out.speed_factor = 1.0 + e;
  out.current_scale = std::max(0.0, model.current_scale + model.current_scale_sd * z_scale);
  out.rotation_rad =
      (model.rotation_deg + model.rotation_sd_deg * z_rotation) * std::numbers::pi / 180.0;
  out.time_offset = model.time_offset_s + model.time_offset_sd_s * z_offset;
  out.perturbation = RandomModes::Draw(model.perturbation_mps, model.perturbation_length,
                                       model.perturbation_time, model.perturbation_modes, rng);
  return out;
}

}  // namespace zermelo::core
