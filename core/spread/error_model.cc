#include "core/spread/error_model.h"

#include <cmath>
#include <string>

#include "core/common/format.h"
#include "core/common/status_macros.h"

namespace zermelo::core {
namespace {

Status CheckFinite(const char* field, double value) {
  if (std::isfinite(value)) return OkStatus();
  return InvalidArgument(std::string(field) + ": must be finite (got " + FormatNumber(value) + ")");
}

Status CheckNonNegative(const char* field, double value) {
  if (std::isfinite(value) && value >= 0.0) return OkStatus();
  return InvalidArgument(std::string(field) + ": must be finite and >= 0 (got " +
                         FormatNumber(value) + ")");
}

}  // namespace

std::string_view SpeedErrorDistributionName(SpeedErrorDistribution distribution) {
  return distribution == SpeedErrorDistribution::kUniform ? "uniform" : "normal";
}

std::optional<SpeedErrorDistribution> ParseSpeedErrorDistribution(std::string_view name) {
  if (name == "normal") return SpeedErrorDistribution::kNormal;
  if (name == "uniform") return SpeedErrorDistribution::kUniform;
  return std::nullopt;
}

Status EtaErrorModel::Validate() const {
  RETURN_IF_ERROR(CheckNonNegative("speed_error", speed_error));
  if (speed_distribution == SpeedErrorDistribution::kUniform && speed_error >= 1.0) {
    return InvalidArgument("speed_error: must be below 1 with the uniform distribution (got " +
                           FormatNumber(speed_error) + "): a member would not move");
  }
  RETURN_IF_ERROR(CheckFinite("current_scale", current_scale));
  RETURN_IF_ERROR(CheckNonNegative("current_scale_sd", current_scale_sd));
  RETURN_IF_ERROR(CheckFinite("rotation_deg", rotation_deg));
  RETURN_IF_ERROR(CheckNonNegative("rotation_sd_deg", rotation_sd_deg));
  RETURN_IF_ERROR(CheckFinite("time_offset_s", time_offset_s));
  RETURN_IF_ERROR(CheckNonNegative("time_offset_sd_s", time_offset_sd_s));
  RETURN_IF_ERROR(CheckNonNegative("perturbation_mps", perturbation_mps));
  RETURN_IF_ERROR(CheckNonNegative("perturbation_length", perturbation_length));
  RETURN_IF_ERROR(CheckNonNegative("perturbation_time", perturbation_time));
  if (perturbation_mps > 0.0 && !(perturbation_length > 0.0)) {
    return InvalidArgument("perturbation_length: must be positive with a perturbation (got " +
                           FormatNumber(perturbation_length) + ")");
  }
  if (perturbation_modes < 1 || perturbation_modes > 1024) {
    return InvalidArgument("perturbation_modes: must be within [1, 1024] (got " +
                           std::to_string(perturbation_modes) + ")");
  }
  return OkStatus();
}

bool EtaErrorModel::IsZero() const {
  return speed_error == 0.0 && current_scale == 1.0 && current_scale_sd == 0.0 &&
         rotation_deg == 0.0 && rotation_sd_deg == 0.0 && time_offset_s == 0.0 &&
         time_offset_sd_s == 0.0 && perturbation_mps == 0.0;
}

}  // namespace zermelo::core
