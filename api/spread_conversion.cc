#include "api/spread_conversion.h"

#include <string>

namespace zermelo::api {

namespace v1 = zermelo::v1;

core::Result<std::optional<core::EtaSpreadOptions>> ToCoreEtaSpread(const v1::EtaSpreadOptions& o,
                                                                    int max_members) {
  if (o.members() < 0) {
    return core::InvalidArgument("eta_spread.members: must be >= 0 (got " +
                                 std::to_string(o.members()) + ")");
  }
  if (o.members() > max_members) {
    return core::InvalidArgument("eta_spread.members: at most " + std::to_string(max_members) +
                                 " (got " + std::to_string(o.members()) + ")");
  }
  if (o.members() == 0) return std::optional<core::EtaSpreadOptions>();
  core::EtaSpreadOptions out;
  out.members = o.members();
  if (o.has_seed()) out.seed = o.seed().value();
  core::EtaErrorModel& m = out.model;
  switch (o.speed_distribution()) {
    case v1::SPEED_ERROR_DISTRIBUTION_UNSPECIFIED:
    case v1::SPEED_ERROR_DISTRIBUTION_NORMAL:
      m.speed_distribution = core::SpeedErrorDistribution::kNormal;
      break;
    case v1::SPEED_ERROR_DISTRIBUTION_UNIFORM:
      m.speed_distribution = core::SpeedErrorDistribution::kUniform;
      break;
    default:
      return core::InvalidArgument("eta_spread.speed_distribution: unknown value " +
                                   std::to_string(o.speed_distribution()));
  }
  if (o.has_speed_error()) m.speed_error = o.speed_error().value();
  if (o.has_current_scale()) m.current_scale = o.current_scale().value();
  if (o.has_current_scale_sd()) m.current_scale_sd = o.current_scale_sd().value();
  if (o.has_rotation_deg()) m.rotation_deg = o.rotation_deg().value();
  if (o.has_rotation_sd_deg()) m.rotation_sd_deg = o.rotation_sd_deg().value();
  if (o.has_time_offset_s()) m.time_offset_s = o.time_offset_s().value();
  if (o.has_time_offset_sd_s()) m.time_offset_sd_s = o.time_offset_sd_s().value();
  if (o.has_perturbation_mps()) m.perturbation_mps = o.perturbation_mps().value();
  if (o.has_perturbation_length_m()) m.perturbation_length = o.perturbation_length_m().value();
  if (o.has_perturbation_time_s()) m.perturbation_time = o.perturbation_time_s().value();
  if (o.perturbation_modes() != 0) m.perturbation_modes = o.perturbation_modes();
  if (o.has_time_cap_factor()) out.time_cap_factor = o.time_cap_factor().value();
  if (o.has_capture_radius_m()) out.capture_radius = o.capture_radius_m().value();
  if (core::Status s = out.Validate(); !s.ok()) {
    // core names its own fields; the proto spells two of them with their units.
    std::string message = s.message();
    if (message.rfind("perturbation_length:", 0) == 0) message.insert(19, "_m");
    if (message.rfind("perturbation_time:", 0) == 0) message.insert(17, "_s");
    if (message.rfind("capture_radius:", 0) == 0) message.insert(14, "_m");
    return core::InvalidArgument("eta_spread." + message);
  }
  return std::optional<core::EtaSpreadOptions>(out);
}

}  // namespace zermelo::api
