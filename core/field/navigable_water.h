// NavigableWater: the grid nodes a mission may not use although they are water, because the sea
// floor there is shallower than the mission's minimum depth or the node lies within its coast
// margin of land. LandObstacles consults it beside the land mask, so every graph edge, smoothing
// shortcut and refined leg avoids those nodes' cells exactly as it avoids land.
//
// The sea floor of a node: the forecast's own bathymetry where it has a value there
// (floor_depth_m: ROMS `h`, or sea_floor_depth_below_sea_level), else the deepest water level of
// the node's column (the run of water levels from the top, as the dive average reads it: the file
// has no current below it). A column that is water at the file's deepest level shows no floor:
// it is at least that deep. A minimum depth below the deepest level of a file without
// bathymetry cannot be decided there, and Build refuses it. A separate bathymetry file, resampled
// onto the nodes (core/forecast/bathymetry_floor.h: the shallowest value in each node's cell),
// takes precedence over the forecast's own where it has a value; it must cover every water node
// of the field's window, else Build refuses it naming `bathymetry`.
//
// The coast: land nodes of the file's surface level (not the grid's edge, which is open sea). A
// node is kept when it is at least coast_margin_m from every land node (straight distance in the
// mission's local frame, over land nodes up to the margin beyond the field's window). A route's
// points each lie in a kept node's cell (LandObstacles' nearest-node land model), so they keep
// at least the margin less half a cell's diagonal from every land node.
//
// Immutable after Build; safe to share between threads.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/common/status.h"
#include "core/field/gridded_field.h"
#include "core/forecast/bathymetry_floor.h"
#include "core/forecast/curvilinear_forecast_data.h"
#include "core/forecast/forecast_data.h"

namespace zermelo::core {

struct WaterLimits {
  double min_depth_m = 0.0;     // 0: any depth
  double coast_margin_m = 0.0;  // 0: up to the coastline
  bool Any() const { return min_depth_m > 0.0 || coast_margin_m > 0.0; }
  // INVALID_ARGUMENT naming min_depth_m or coast_margin_m: finite, >= 0, within what an ocean
  // and a mission's area allow (12 km, 500 km).
  Status Validate() const;
};

class NavigableWater {
 public:
  // Over the nodes `field` holds. `data` is the forecast the field was built from before any dive
  // average (its levels show the floor). `file` (may be null): a separate bathymetry resampled
  // onto data's grid. INVALID_ARGUMENT naming min_depth_m or bathymetry as said above.
  static Result<NavigableWater> Build(const ForecastData& data, const GriddedCurrentField& field,
                                      const WaterLimits& limits,
                                      const ResampledFloor* file = nullptr);
  static Result<NavigableWater> Build(const CurvilinearForecastData& data,
                                      const GriddedCurrentField& field, const WaterLimits& limits,
                                      const ResampledFloor* file = nullptr);

  // Whether the limits refuse grid node (x, y) of the file's grid; false outside the window.
  bool Blocked(std::size_t x, std::size_t y) const {
    if (x < window_.x0 || y < window_.y0) return false;
    x -= window_.x0;
    y -= window_.y0;
    return x < window_.n_x && y < window_.n_y && blocked_[y * window_.n_x + x] != 0;
  }
  // Why node (x, y) is refused, in words ("the sea floor is 23 m deep, shallower than min_depth_m
  // 50 m"); empty when it is not.
  std::string Reason(std::size_t x, std::size_t y) const;
  // The limits in words, for an unreachable goal: "water at least 50 m deep and 2 km from land".
  std::string Describe() const;
  const WaterLimits& limits() const { return limits_; }

  // The window's water nodes whose sea floor is shallower than depth_m (a dive band's bottom).
  struct FloorCount {
    std::size_t water = 0;
    std::size_t shallower = 0;
    double shallowest_m = 0.0;  // of those; 0 when there are none
    bool bathymetry = false;    // every floor counted came from a bathymetry (FloorSource)
  };
  FloorCount CountShallowerThan(double depth_m) const;
  // Where the floors come from: "the forecast's bathymetry" or "the bathymetry 'gebco.nc'".
  const std::string& FloorSource() const { return floor_source_; }

 private:
  template <typename Data>
  static Result<NavigableWater> BuildFrom(const Data& data, const GriddedCurrentField& field,
                                          const WaterLimits& limits, const ResampledFloor* file);

  WaterLimits limits_;
  std::string floor_source_ = "the forecast's bathymetry";
  GridWindow window_;
  std::vector<std::uint8_t> blocked_;            // [y][x] over the window
  std::vector<float> floor_m_;                   // the floor (NaN: land), [y][x] over the window
  std::vector<std::uint8_t> floor_from_levels_;  // 0 forecast's bathymetry, 1 levels, 2 file
  std::vector<float> coast_m_;  // distance to the nearest land node; empty without a margin
};

}  // namespace zermelo::core
