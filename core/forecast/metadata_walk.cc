#include "core/forecast/metadata_walk.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

#include <netcdf.h>

namespace zermelo::core {

int WalkMetadata(int ncid) {
  int n_dims = 0;
  int n_vars = 0;
  int n_global_atts = 0;
  int unlimited = -1;
  if (nc_inq(ncid, &n_dims, &n_vars, &n_global_atts, &unlimited) != NC_NOERR) {
    return kProbeCallFailed;
  }
  // The root group's own dimensions are n_dims (nc_inq counts those of the group).
  std::vector<int> dim_ids(static_cast<std::size_t>(std::max(n_dims, 0)));
  int n_ids = 0;
  if (nc_inq_dimids(ncid, &n_ids, dim_ids.data(), 0) != NC_NOERR || n_ids != n_dims) {
    return kProbeCallFailed;
  }
  std::array<char, NC_MAX_NAME + 1> name{};
  for (int d = 0; d < n_ids; ++d) {
    std::size_t length = 0;
    if (nc_inq_dim(ncid, dim_ids[static_cast<std::size_t>(d)], name.data(), &length) != NC_NOERR) {
      return kProbeCallFailed;
    }
  }
  const auto walk_atts = [&](int varid, int n_atts) {
    for (int a = 0; a < n_atts; ++a) {
      nc_type type = NC_NAT;
      std::size_t length = 0;
      if (nc_inq_attname(ncid, varid, a, name.data()) != NC_NOERR ||
          nc_inq_att(ncid, varid, name.data(), &type, &length) != NC_NOERR) {
        return false;
      }
    }
    return true;
  };
  if (!walk_atts(NC_GLOBAL, n_global_atts)) return kProbeCallFailed;
  std::array<int, NC_MAX_VAR_DIMS> var_dims{};
  for (int v = 0; v < n_vars; ++v) {
    nc_type type = NC_NAT;
    int n_var_dims = 0;
    int n_atts = 0;
    if (nc_inq_varndims(ncid, v, &n_var_dims) != NC_NOERR || n_var_dims > NC_MAX_VAR_DIMS ||
        nc_inq_var(ncid, v, name.data(), &type, &n_var_dims, var_dims.data(), &n_atts) !=
            NC_NOERR ||
        !walk_atts(v, n_atts)) {
      return kProbeCallFailed;
    }
  }
  nc_close(ncid);
  return kProbeWalked;
}

}  // namespace zermelo::core
