// One leg's search problem through a real forecast file, for the benchmarks that time core::Search
// alone (edge, corridor): zermelo-plan's forecast mode before it took the client's flags and
// api/'s conversion, kept here so that their figures stay comparable run to run.
//
// ForecastFlags holds the flags as typed; BuildForecastSetup() loads the file, averages it over
// the dive band when one is given, centres a LocalFrame on the mission, builds the field, its
// land mask as obstacles and a graph around start and goal, and checks start, goal and departure
// against the forecast. Errors are INVALID_ARGUMENT (or the reader's code) whose message starts
// with the flag, e.g. "--start: (-124.2, 48.3) is on land in wa_RTOFS_global.nc".
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "core/common/status.h"
#include "core/field/gridded_field.h"
#include "core/field/land_obstacles.h"
#include "core/forecast/dive_profile.h"
#include "core/forecast/load_forecast.h"
#include "core/geo/local_frame.h"
#include "core/graph/grid_graph.h"
#include "core/search/search.h"

namespace zermelo::bench {

struct ForecastFlags {
  std::string forecast;  // path of the netCDF file
  std::string start;     // LON,LAT
  std::string goal;
  std::optional<std::string> depart;  // RFC 3339; default: the forecast's first time step
  std::string speed = "0.3";          // m/s through the water
  std::string grid_m = "2000";
  std::string sectors = "3";
  std::string method = "zatve";
  std::optional<std::string> dive_to;   // metres; without it the glider flies at the surface
  std::optional<std::string> climb_to;  // metres, default 0 with --dive-to
  std::string interpolation = "bilinear,linear,linear";  // SPACE,DEPTH,TIME
  std::optional<std::string> u_variable;
  std::optional<std::string> v_variable;
  std::optional<std::string> tolerance;
  std::optional<std::string> timeout_s;
};

// Everything one forecast run needs. Movable: what `problem` points into lives on the heap.
struct ForecastSetup {
  std::string path;
  core::ForecastGrid forecast;  // as planned through: dive-band averaged when asked
  double load_s = 0.0;          // reading the file and building the field
  std::optional<core::DiveProfile> dive;
  core::LonLat start;
  core::LonLat goal;
  std::unique_ptr<const core::GriddedCurrentField> field;
  std::unique_ptr<const core::LandObstacles> land;
  std::unique_ptr<const core::GridGraph> graph;
  core::SearchProblem problem;
  core::SearchOptions options;
  std::optional<double> timeout_s;
};

// The largest graph the forecast mode builds, in vertices.
inline constexpr double kMaxForecastVertices = 4.0e6;

core::Result<ForecastSetup> BuildForecastSetup(const ForecastFlags& flags);

}  // namespace zermelo::bench
