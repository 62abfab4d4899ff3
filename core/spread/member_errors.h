// One Monte Carlo member's errors (core/spread/error_model.h), drawn from its own random stream:
// a 64-bit Mersenne Twister seeded from (seed, member index) alone, so that a member is the same
// whichever thread flies it, in whatever order, and whatever the number of members.
#pragma once

#include <cstdint>

#include "core/spread/error_model.h"
#include "core/spread/random_modes.h"

namespace zermelo::core {

struct MemberErrors {
  double speed_factor = 1.0;   // 1 + e: the speed through the water is the plan's times this
  double current_scale = 1.0;  // c >= 0
  double rotation_rad = 0.0;   // theta, counterclockwise
  double time_offset = 0.0;    // dt: the member's ocean at t is the forecast's at t + dt
  RandomModes perturbation;    // w'
};

// `model` must be valid (EtaErrorModel::Validate).
MemberErrors DrawMemberErrors(const EtaErrorModel& model, std::uint64_t seed, int member);

}  // namespace zermelo::core
