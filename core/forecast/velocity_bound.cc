#include "core/forecast/velocity_bound.h"

#include <cmath>
#include <cstddef>
#include <utility>

#include "core/common/format.h"
#include "core/common/status_macros.h"

namespace zermelo::core {
namespace {

Status TooFast(const std::string& file, const std::string& name, double value, std::size_t i) {
  std::string message = file;
  message += ": velocity '" + name + "' is " + FormatNumber(value) + " m/s at index ";
  message += std::to_string(i) + " of the decoded grid, beyond " + FormatNumber(kMaxCurrentMps);
  message +=
      " m/s, which no ocean current reaches (a wrong scale_factor or units, or a fill value the "
      "file does not declare?)";
  return InvalidArgument(std::move(message));
}

Status Check(const std::string& file, const std::string& name, std::span<const float> values) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double value = values[i];
    if (!std::isnan(value) && std::abs(value) > kMaxCurrentMps) {
      return TooFast(file, name, value, i);
    }
  }
  return OkStatus();
}

}  // namespace

Status CheckVelocityBound(const std::string& file, const std::string& u_name,
                          std::span<const float> u, const std::string& v_name,
                          std::span<const float> v) {
  RETURN_IF_ERROR(Check(file, u_name, u));
  return Check(file, v_name, v);
}

}  // namespace zermelo::core
