// A separate bathymetry (bathymetry.h) resampled onto a forecast's grid nodes: the sea floor the
// water limits (core/field/navigable_water.h) and the dive band (dive_profile.h) use in place of
// the forecast's own.
//
// Conservative, as a pilot wants it: a node's floor is the SHALLOWEST bathymetry sample in its
// cell, so a shoal between forecast nodes never vanishes (a bilinear or nearest sample at the node
// would drop a 1 km bank between 4 km nodes). The cell is the polygon through the midpoints to the
// node's 8 neighbours (lon/lat, longitude scaled by cos(latitude)): a regular grid's axis
// midpoints exactly, and on a curvilinear grid the planner's land model (each point belongs to
// its nearest node) to second order. So every bathymetry sample falls in the cell of the node that
// owns the points round it, a sample on the edge between two cells (within 1e-7 degrees) in both,
// and no route point lies at a sample shallower than the minimum depth: the route keeps off every
// shoal at the bathymetry's own resolution. A cell holding no sample (a bathymetry coarser than
// the forecast) takes the shallowest of the four samples round the node. Why not check each leg
// against the bathymetry at its own resolution: the planner's obstacles are per node
// (LandObstacles), and one floor per node keeps the graph, smoothing and refinement on one land
// model and the cost of a plan unchanged.
//
// A node outside the bathymetry's extent is not covered (the mission then refuses the file, naming
// `bathymetry`); a covered node whose footprint holds only fill values keeps the forecast's own
// floor (floor_depth_m, NaN when it has none). Land in the bathymetry (depth <= 0) stays as it is:
// every positive minimum depth refuses it. Land nodes of the forecast are left NaN.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/forecast/bathymetry.h"
#include "core/forecast/curvilinear_forecast_data.h"
#include "core/forecast/forecast_data.h"

namespace zermelo::core {

struct ResampledFloor {
  std::string source;                   // "the bathymetry 'gebco.nc'", for reasons and warnings
  std::vector<float> depth_m;           // per forecast cell ([y][x]), positive down; NaN: none
  std::vector<std::uint8_t> covered;    // 1: the node lies inside the bathymetry's extent
  std::vector<std::uint8_t> from_file;  // 1: depth_m is the file's, 0: the forecast's own
};

ResampledFloor ResampleFloor(const Bathymetry& bathymetry, const ForecastData& data);
ResampledFloor ResampleFloor(const Bathymetry& bathymetry, const CurvilinearForecastData& data);

}  // namespace zermelo::core
