// Loading ocean-current forecasts on curvilinear (ROMS) and projected grids into
// CurvilinearForecastData. Regular lon/lat grids go through ReadForecast (netcdf_reader.h), which
// rejects these grids with FAILED_PRECONDITION pointing here; this reader rejects regular grids
// the same way. netCDF-C is not thread-safe: call at load time only, from one thread.
#pragma once

#include <string>
#include <string_view>

#include "core/common/status.h"
#include "core/forecast/curvilinear_forecast_data.h"
#include "core/forecast/netcdf_reader.h"

namespace zermelo::core {

// Reads the whole forecast in `path` (velocity variables chosen as in ReadForecast):
// - ROMS C-grid (u on (eta_u, xi_u), v on (eta_v, xi_v), cell centres lon_rho/lat_rho): u is
//   averaged to rho points between its xi-neighbours u(y, x-1), u(y, x) and v between its
//   eta-neighbours v(y-1, x), v(y, x); a rho point lacking a neighbour in the array is land; a
//   neighbour that mask_u/mask_v (rounded, so packed masks work) marks as land counts as a
//   closed wall (0 m/s), as in ROMS itself; mask_rho 0 is land. Rotated by `angle`.
// - Collocated u/v on 2-D longitude/latitude (e.g. a polar-stereographic grid): rotated by
//   `angle` if present, else through PROJ (grid_projection.h) from u's grid_mapping variable (its
//   proj4_string, else CF polar_stereographic attributes) and the 1-D x/y coordinate variables
//   (m or km): beta is the direction of the projection's x axis at each cell's file lon/lat.
//   The file's longitude/latitude are kept as the cell positions, but must lie within one grid
//   spacing of where the projection puts the x/y coordinates (INVALID_ARGUMENT otherwise).
// Rotation: the grid x axis points beta counter-clockwise from east; u_east = u cos(beta) -
// v sin(beta), v_north = u sin(beta) + v cos(beta). Unpacking, fill and the water mask follow
// ReadForecast.
// ROMS sigma levels (s_rho, or standard_name ocean_s_coordinate*): every level of u and v is
// averaged and rotated as above, then each column is resampled linearly in depth onto fixed
// levels (GliderDepthLevels, down to the deepest water column's h) with the file's s_rho, Cs_r,
// hc, Vtransform (1 or 2), h and zeta (0 if absent); see roms_vertical.h. A level deeper than the
// column's sea floor or its deepest rho point (+1 m) is land; above the top rho point the top
// value holds.
// Errors name the file: NOT_FOUND (no file or no velocity), INVALID_ARGUMENT (not netCDF, bad
// shapes or axes, a PROJ string PROJ rejects, coordinates that disagree with the projection),
// FAILED_PRECONDITION (a regular lon/lat grid, a grid or rotation this reader does not handle, a
// sigma file lacking Cs_r, hc, Vtransform or h, or a Vtransform other than 1 or 2, with the
// reason).
Result<CurvilinearForecastData> ReadCurvilinearForecast(const std::string& path,
                                                        const ReadOptions& options = {});

// The same over a netCDF file's bytes in memory (nc_open_mem), named `name` as a path would be.
Result<CurvilinearForecastData> ReadCurvilinearForecastFromMemory(const std::string& name,
                                                                  std::string_view bytes,
                                                                  const ReadOptions& options = {});

}  // namespace zermelo::core
