#include "core/forecast/metadata_walk.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

#include <netcdf.h>

namespace zermelo::core {

int WalkMetadata(int ncid, int* nc_status) {
  // Each call's status, kept when it fails.
  const auto ok = [nc_status](int rc) {
    *nc_status = rc;
    return rc == NC_NOERR;
  };
  int n_dims = 0;
  int n_vars = 0;
  int n_global_atts = 0;
  int unlimited = -1;
  if (!ok(nc_inq(ncid, &n_dims, &n_vars, &n_global_atts, &unlimited))) {
    return kProbeCallFailed;
  }
  // The root group's own dimensions are n_dims (nc_inq counts those of the group).
  std::vector<int> dim_ids(static_cast<std::size_t>(std::max(n_dims, 0)));
  int n_ids = 0;
  if (!ok(nc_inq_dimids(ncid, &n_ids, dim_ids.data(), 0)) || n_ids != n_dims) {
    return kProbeCallFailed;
  }
  std::array<char, NC_MAX_NAME + 1> name{};
  for (int d = 0; d < n_ids; ++d) {
    std::size_t length = 0;
    if (!ok(nc_inq_dim(ncid, dim_ids[static_cast<std::size_t>(d)], name.data(), &length))) {
      return kProbeCallFailed;
    }
  }
  const auto walk_atts = [&](int varid, int n_atts) {
    for (int a = 0; a < n_atts; ++a) {
      nc_type type = NC_NAT;
      std::size_t length = 0;
      if (!ok(nc_inq_attname(ncid, varid, a, name.data())) ||
          !ok(nc_inq_att(ncid, varid, name.data(), &type, &length))) {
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
    if (!ok(nc_inq_varndims(ncid, v, &n_var_dims)) || n_var_dims > NC_MAX_VAR_DIMS ||
        !ok(nc_inq_var(ncid, v, name.data(), &type, &n_var_dims, var_dims.data(), &n_atts)) ||
        !walk_atts(v, n_atts)) {
      return kProbeCallFailed;
    }
  }
  nc_close(ncid);
  return kProbeWalked;
}

}  // namespace zermelo::core
