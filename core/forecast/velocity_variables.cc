#include "core/forecast/velocity_variables.h"

#include <array>
#include <optional>
#include <string_view>

namespace zermelo::core {
namespace {

struct NamePair {
  std::string_view u;
  std::string_view v;
  bool grid_relative;
};

constexpr std::array kStandardNames = {
    NamePair{"eastward_sea_water_velocity", "northward_sea_water_velocity", false},
    NamePair{"surface_eastward_sea_water_velocity", "surface_northward_sea_water_velocity", false},
    NamePair{"baroclinic_eastward_sea_water_velocity", "baroclinic_northward_sea_water_velocity",
             false},
    NamePair{"sea_water_x_velocity", "sea_water_y_velocity", true},
    NamePair{"x_sea_water_velocity", "y_sea_water_velocity", true},
    NamePair{"sea_water_surface_x_velocity", "sea_water_surface_y_velocity", true},
};

constexpr std::array kKnownNames = {
    NamePair{"uo", "vo", false},
    NamePair{"water_u", "water_v", false},
    NamePair{"u", "v", false},
    NamePair{"vozocrtx", "vomecrty", false},
};

// The numeric variable with this standard_name and the most dimensions (3-D over barotropic).
std::optional<int> FindByStandardName(const NcFile& file, std::string_view standard_name) {
  std::optional<int> best;
  std::size_t best_dims = 0;
  for (int varid = 0; varid < file.NumVariables(); ++varid) {
    const auto name = file.TextAttribute(varid, "standard_name");
    const std::size_t ndims = file.VariableDims(varid).size();
    if (name && *name == standard_name && file.IsNumeric(varid) && ndims > best_dims) {
      best = varid;
      best_dims = ndims;
    }
  }
  return best;
}

VelocityVariables Make(const NcFile& file, int u_id, int v_id, bool grid_relative) {
  return {u_id, v_id, file.VariableName(u_id), file.VariableName(v_id), grid_relative};
}

Result<VelocityVariables> FromOverrides(const NcFile& file, const std::string& u_name,
                                        const std::string& v_name) {
  if (u_name.empty() || v_name.empty()) {
    return InvalidArgument("ReadOptions: set both u_variable and v_variable, or neither");
  }
  const auto u = file.FindVariable(u_name);
  const auto v = file.FindVariable(v_name);
  if (!u || !v) {
    return NotFound(file.name() + ": variable '" + (u ? v_name : u_name) + "' not found");
  }
  return Make(file, *u, *v, false);
}

}  // namespace

Result<VelocityVariables> FindVelocityVariables(const NcFile& file, const std::string& u_override,
                                                const std::string& v_override) {
  if (!u_override.empty() || !v_override.empty()) {
    return FromOverrides(file, u_override, v_override);
  }
  for (const NamePair& pair : kStandardNames) {
    const auto u = FindByStandardName(file, pair.u);
    const auto v = FindByStandardName(file, pair.v);
    if (u && v) return Make(file, *u, *v, pair.grid_relative);
  }
  for (const NamePair& pair : kKnownNames) {
    const auto u = file.FindVariable(std::string(pair.u));
    const auto v = file.FindVariable(std::string(pair.v));
    if (u && v && file.IsNumeric(*u) && file.IsNumeric(*v)) {
      return Make(file, *u, *v, pair.grid_relative);
    }
  }
  return NotFound(file.name() +
                  ": no velocity variables found (looked for standard_name "
                  "eastward/northward_sea_water_velocity and names uo/vo, water_u/water_v, u/v, "
                  "vozocrtx/vomecrty; set ReadOptions::u_variable/v_variable to choose)");
}

}  // namespace zermelo::core
