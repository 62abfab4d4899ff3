// The ETA spread's flags (--eta-spread N and the error model's main parameters) and the
// EtaSpreadOptions they become, for `zermelo plan` / `zermelo departure` and zermelo-plan alike.
// A model flag without --eta-spread is a UsageError naming it; unset flags leave the server's
// defaults (mission.proto's EtaSpreadOptions, core/spread/error_model.h).
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "zermelo/v1/mission.pb.h"

namespace zermelo::mission_cli {

struct SpreadFlags {
  int members = 0;             // --eta-spread N; 0 = none
  std::string seed;            // --spread-seed
  std::string speed_error;     // --spread-speed-error FRACTION
  std::string speed_dist;      // --spread-speed-dist normal|uniform
  std::string scale_sd;        // --spread-current-scale-sd FRACTION
  std::string rotation_sd;     // --spread-rotation-sd DEG
  std::string time_offset_sd;  // --spread-time-offset-sd DURATION
  std::string perturbation;    // --spread-perturbation-mps M/S
  std::string length;          // --spread-length-m M
};

void AddSpreadFlags(CLI::App* command, SpreadFlags* flags);

// Sets request->eta_spread from the flags (nothing when --eta-spread is 0 and no model flag is
// set); `analytic`: durations are plain numbers in the field's time. Throws UsageError.
void ApplySpreadFlags(const SpreadFlags& flags, bool analytic,
                      zermelo::v1::MissionRequest* request);

}  // namespace zermelo::mission_cli
