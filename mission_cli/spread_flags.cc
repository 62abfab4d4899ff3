#include "mission_cli/spread_flags.h"

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "mission_cli/mission_flags.h"
#include "mission_cli/time_text.h"
#include "mission_cli/usage_error.h"

namespace zermelo::mission_cli {

namespace v1 = zermelo::v1;

void AddSpreadFlags(CLI::App* command, SpreadFlags* flags) {
  command
      ->add_option("--eta-spread", flags->members,
                   "also re-fly the route N times under forecast and glider errors and report "
                   "the P10/P50/P90 arrival and the share that cannot fly (0 = off; at most "
                   "1000)")
      ->type_name("N")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--spread-seed", flags->seed, "the spread's random seed (default 1)")
      ->type_name("INT");
  command
      ->add_option("--spread-speed-error", flags->speed_error,
                   "speed through the water off by this fraction: the normal's sd or the "
                   "uniform's half-width (default 0.05)")
      ->type_name("FRACTION");
  command
      ->add_option("--spread-speed-dist", flags->speed_dist,
                   "normal (default) or uniform speed error")
      ->type_name("NAME");
  command
      ->add_option("--spread-current-scale-sd", flags->scale_sd,
                   "sd of the factor on the forecast's currents (default 0.2)")
      ->type_name("FRACTION");
  command
      ->add_option("--spread-rotation-sd", flags->rotation_sd,
                   "sd of the rotation of the forecast's currents, degrees (default 15)")
      ->type_name("DEG");
  command
      ->add_option("--spread-time-offset-sd", flags->time_offset_sd,
                   "sd of the forecast's timing error (default 3h; analytic: a number)")
      ->type_name("DURATION");
  command
      ->add_option("--spread-perturbation-mps", flags->perturbation,
                   "RMS speed of the smooth random current added (default 0.05; 0 = none)")
      ->type_name("FLOAT (m/s)");
  command
      ->add_option("--spread-length-m", flags->length,
                   "decorrelation length of the random current, m (default 20000)")
      ->type_name("FLOAT (m)");
}

void ApplySpreadFlags(const SpreadFlags& flags, bool analytic, v1::MissionRequest* request) {
  const std::vector<std::pair<const char*, const std::string*>> model = {
      {"--spread-seed", &flags.seed},
      {"--spread-speed-error", &flags.speed_error},
      {"--spread-speed-dist", &flags.speed_dist},
      {"--spread-current-scale-sd", &flags.scale_sd},
      {"--spread-rotation-sd", &flags.rotation_sd},
      {"--spread-time-offset-sd", &flags.time_offset_sd},
      {"--spread-perturbation-mps", &flags.perturbation},
      {"--spread-length-m", &flags.length}};
  if (flags.members == 0) {
    for (const auto& [name, text] : model) {
      if (!text->empty()) throw UsageError(std::string(name) + ": needs --eta-spread N");
    }
    return;
  }
  v1::EtaSpreadOptions* out = request->mutable_eta_spread();
  out->set_members(flags.members);
  if (!flags.seed.empty()) {
    const double seed = NonNegativeFlagNumber("--spread-seed", flags.seed, "a whole number");
    if (seed != static_cast<double>(static_cast<std::uint64_t>(seed)) || seed >= 0x1p64) {
      throw UsageError("--spread-seed: " + Quoted(flags.seed) + " is not a whole number >= 0");
    }
    out->mutable_seed()->set_value(static_cast<std::uint64_t>(seed));
  }
  if (!flags.speed_error.empty()) {
    out->mutable_speed_error()->set_value(
        NonNegativeFlagNumber("--spread-speed-error", flags.speed_error, "a fraction"));
  }
  if (flags.speed_dist == "uniform") {
    out->set_speed_distribution(v1::SPEED_ERROR_DISTRIBUTION_UNIFORM);
  } else if (flags.speed_dist == "normal") {
    out->set_speed_distribution(v1::SPEED_ERROR_DISTRIBUTION_NORMAL);
  } else if (!flags.speed_dist.empty()) {
    throw UsageError("--spread-speed-dist: " + Quoted(flags.speed_dist) +
                     " is not one of normal, uniform");
  }
  if (!flags.scale_sd.empty()) {
    out->mutable_current_scale_sd()->set_value(
        NonNegativeFlagNumber("--spread-current-scale-sd", flags.scale_sd, "a fraction"));
  }
  if (!flags.rotation_sd.empty()) {
    out->mutable_rotation_sd_deg()->set_value(
        NonNegativeFlagNumber("--spread-rotation-sd", flags.rotation_sd, "degrees"));
  }
  if (!flags.time_offset_sd.empty()) {
    if (analytic) {
      out->mutable_time_offset_sd_s()->set_value(NonNegativeFlagNumber(
          "--spread-time-offset-sd", flags.time_offset_sd, "the field's own time units"));
    } else {
      const std::optional<double> seconds = ParseDurationSeconds(flags.time_offset_sd);
      if (!seconds || *seconds < 0.0) {
        throw UsageError("--spread-time-offset-sd: " + Quoted(flags.time_offset_sd) +
                         " is not a duration >= 0 (e.g. 3h, 30min, or seconds)");
      }
      out->mutable_time_offset_sd_s()->set_value(*seconds);
    }
  }
  if (!flags.perturbation.empty()) {
    out->mutable_perturbation_mps()->set_value(
        NonNegativeFlagNumber("--spread-perturbation-mps", flags.perturbation, "m/s"));
  }
  if (!flags.length.empty()) {
    out->mutable_perturbation_length_m()->set_value(
        PositiveFlagNumber("--spread-length-m", flags.length, "m"));
  }
}

}  // namespace zermelo::mission_cli
