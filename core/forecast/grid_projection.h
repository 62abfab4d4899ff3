// The map projection of a projected forecast grid (1-D x/y coordinates plus a CF grid mapping),
// evaluated through PROJ rather than hand-written formulas: cell positions in lon/lat and the
// direction of the grid x axis, which grid-relative (x/y) velocities are rotated by.
//
// Internal to core/forecast. A GridProjection owns its own PJ_CONTEXT, so two objects may be used
// from two threads, but one object from one thread at a time; like netCDF, it is meant for load
// time only.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/common/status.h"
#include "core/forecast/nc_file.h"

namespace zermelo::core {

struct LonLatDeg {
  double lon_deg = 0.0;  // -180..180
  double lat_deg = 0.0;
};

struct ProjectedXyM {
  double x_m = 0.0;  // easting, metres
  double y_m = 0.0;  // northing, metres
};

class GridProjection {
 public:
  // A projected CRS from a PROJ string ("+proj=stere +lat_0=90 ...", "+type=crs" optional) or any
  // other definition proj_create accepts. INVALID_ARGUMENT with PROJ's reason if PROJ rejects it or
  // it is not a projected CRS. PROJ's own log output is captured, not printed.
  static Result<GridProjection> Create(const std::string& definition);

  GridProjection(GridProjection&& other) noexcept;
  GridProjection& operator=(GridProjection&& other) noexcept;
  GridProjection(const GridProjection&) = delete;
  GridProjection& operator=(const GridProjection&) = delete;
  ~GridProjection();

  // Projected metres (whatever the CRS's own axis unit) to lon/lat; INVALID_ARGUMENT if PROJ
  // cannot invert the point.
  Result<LonLatDeg> ToLonLat(ProjectedXyM xy) const;
  // Lon/lat to projected metres; INVALID_ARGUMENT if PROJ cannot project the point.
  Result<ProjectedXyM> ToProjected(LonLatDeg lon_lat) const;
  // Angle (radians, counter-clockwise from true east, in -pi..pi) of the grid +x axis at `xy`:
  // the geodesic azimuth (GeographicLib, on the CRS's ellipsoid) from the point 1 m before `xy`
  // to the point 1 m after it along x, both unprojected by PROJ.
  Result<double> XAxisAngleRad(ProjectedXyM xy) const;
  // The same at a geographic position (projected first).
  Result<double> XAxisAngleRad(LonLatDeg lon_lat) const;

  // Geodesic distance (metres) between two points on the CRS's ellipsoid.
  double DistanceM(LonLatDeg a, LonLatDeg b) const;

  // The semi-major axis and flattening of the CRS's ellipsoid.
  double semi_major_axis_m() const;
  double flattening() const;

 private:
  struct State;
  explicit GridProjection(std::unique_ptr<State> state);

  std::unique_ptr<State> state_;
};

// A projected grid as the file describes it: the projection of its grid-mapping variable and its
// 1-D x/y coordinates converted to metres.
struct ProjectedGrid {
  std::string definition;  // the PROJ string used (from the file, or built from CF attributes)
  GridProjection projection;
  std::vector<double> x_m;
  std::vector<double> y_m;
};

// The PROJ string for the grid-mapping variable `mapping_id`: its proj4_string (or proj4)
// attribute when present, which is trusted over the CF attributes (MET Norway files contradict
// themselves in longitude_of_projection_origin); otherwise built from the CF attributes of
// grid_mapping_name "polar_stereographic" (the mapping is listed in the .cc).
// FAILED_PRECONDITION naming the file if neither is there.
Result<std::string> ProjStringFromGridMapping(const NcFile& file, int mapping_id);

// The projection of `mapping_id` and the 1-D coordinate variables `x_id`, `y_id` (units "m",
// "km" or none, meaning metres). Errors name the file and the grid mapping: INVALID_ARGUMENT (PROJ
// rejects the string, unknown x/y units), FAILED_PRECONDITION (as ProjStringFromGridMapping).
Result<ProjectedGrid> ReadProjectedGrid(const NcFile& file, int mapping_id, int x_id, int y_id);

}  // namespace zermelo::core
