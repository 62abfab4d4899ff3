// Finding the current components in a netCDF file: by CF standard_name, then by a table of names
// that known models use, unless the caller names them. Internal to core/forecast; load time only.
#pragma once

#include <string>

#include "core/common/status.h"
#include "core/forecast/nc_file.h"

namespace zermelo::core {

struct VelocityVariables {
  int u_id = -1;
  int v_id = -1;
  std::string u_name;
  std::string v_name;
  // True when the standard_name says x/y (grid-relative, needs rotation to east/north).
  bool grid_relative = false;
};

// Explicit names win (both or neither: INVALID_ARGUMENT otherwise; NOT_FOUND if absent). Then
// eastward/northward_sea_water_velocity (and surface variants), then grid-relative x/y standard
// names, then uo/vo, water_u/water_v, u/v, vozocrtx/vomecrty. NOT_FOUND naming the file if none.
Result<VelocityVariables> FindVelocityVariables(const NcFile& file, const std::string& u_override,
                                                const std::string& v_override);

}  // namespace zermelo::core
