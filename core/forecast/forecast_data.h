// ForecastData: a forecast on a regular lon/lat grid as loaded from a file, before interpolation.
//
// Layout for fast bilinear (space) and linear (depth, time) interpolation: every array is one
// contiguous float32 block, time-major, index ((t * n_depth + k) * n_lat + j) * n_lon + i. Axes
// are strictly increasing (lon_deg in -180..180, lat_deg south to north, depth_m positive down,
// time_unix_s seconds since the Unix epoch, UTC). Immutable once loaded; reads from many threads
// are safe.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/forecast/file_identity.h"
#include "core/forecast/reference_time.h"

namespace zermelo::core {

struct ForecastData {
  std::string path;        // the file it came from, as ReadOptions::source_name names it
  std::string u_variable;  // the netCDF variable names used for u (east) and v (north)
  std::string v_variable;
  // The run's analysis time and where it was found (reference_time.h); the file's version
  // (stat) as read, when it was read from a file (LoadForecast), not from memory.
  ReferenceTime reference;
  std::optional<FileIdentity> file;

  std::vector<double> lon_deg;      // WGS84 longitude, strictly increasing, within -180..180
  std::vector<double> lat_deg;      // strictly increasing
  std::vector<double> depth_m;      // positive down, increasing; {0} for surface-only files
  std::vector<double> time_unix_s;  // strictly increasing

  // Eastward and northward velocity in m/s, [time][depth][lat][lon]; NaN on land (mask 0).
  std::vector<float> u_mps;
  std::vector<float> v_mps;
  // 1 = water, 0 = land or no data, [depth][lat][lon]: a cell is water when u and v hold data
  // at every time step, so the coastline may change with depth but not with time.
  std::vector<std::uint8_t> water_mask;
  // The sea floor's depth in metres (positive down) per cell, [lat][lon], from the file's own
  // bathymetry (a variable with standard_name sea_floor_depth_below_sea_level); NaN where it has
  // none. Empty when the file carries no bathymetry (sea_floor.h then reads the floor from the
  // deepest water level).
  std::vector<float> floor_depth_m;

  std::size_t n_lon() const { return lon_deg.size(); }
  std::size_t n_lat() const { return lat_deg.size(); }
  std::size_t n_depth() const { return depth_m.size(); }
  std::size_t n_time() const { return time_unix_s.size(); }

  // Index into u_mps / v_mps.
  std::size_t Index(std::size_t t, std::size_t k, std::size_t j, std::size_t i) const {
    return ((t * n_depth() + k) * n_lat() + j) * n_lon() + i;
  }
  // Index into water_mask.
  std::size_t MaskIndex(std::size_t k, std::size_t j, std::size_t i) const {
    return (k * n_lat() + j) * n_lon() + i;
  }
  bool IsWater(std::size_t k, std::size_t j, std::size_t i) const {
    return water_mask[MaskIndex(k, j, i)] != 0;
  }
  // Heap bytes held by the axes and arrays (for the byte-bounded forecast cache).
  std::size_t BytesHeld() const;
};

}  // namespace zermelo::core
