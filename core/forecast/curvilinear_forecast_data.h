// CurvilinearForecastData: a forecast on a curvilinear (ROMS) or projected grid as loaded from a
// file, with velocities already rotated to east/north and averaged to the cell centres.
//
// The grid is a 2-D array of cell centres, rows y (ROMS eta, projected Y) by columns x (ROMS
// xi, projected X), in the file's index order (curvilinear axes cannot be sorted). Every array
// is one contiguous block: lon/lat [y][x], u/v time-major ((t * n_depth + k) * n_y + y) * n_x
// + x like ForecastData, water_mask [depth][y][x]. Immutable once loaded; reads from many
// threads are safe.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/forecast/file_identity.h"
#include "core/forecast/reference_time.h"

namespace zermelo::core {

struct CurvilinearForecastData {
  std::string path;        // the file it came from, as ReadOptions::source_name names it
  std::string u_variable;  // the netCDF variable names used for u and v (maybe grid-relative)
  std::string v_variable;
  // The run's analysis time and where it was found (reference_time.h); the file's version
  // (stat) as read, when it was read from a file (LoadForecast), not from memory.
  ReferenceTime reference;
  std::optional<FileIdentity> file;

  std::size_t n_x = 0;  // columns: xi / X
  std::size_t n_y = 0;  // rows: eta / Y
  // WGS84 position of each cell centre, [y][x]; longitude within -180..180.
  std::vector<double> lon_deg;
  std::vector<double> lat_deg;
  // Positive down, increasing, common to all columns; {0} for surface-only files. For ROMS sigma
  // files these are fixed levels (GliderDepthLevels in roms_vertical.h) below the instantaneous
  // sea surface, resampled from each column's s_rho levels; levels below a column's sea floor are
  // land in water_mask.
  std::vector<double> depth_m;
  std::vector<double> time_unix_s;  // strictly increasing

  // Eastward and northward velocity in m/s at the cell centres, [time][depth][y][x]; NaN on land.
  std::vector<float> u_mps;
  std::vector<float> v_mps;
  // 1 = water, 0 = land or no data, [depth][y][x]: water when the cell is water in the file's
  // masks and u and v hold data at every time step (so below the sea floor is land, per level).
  std::vector<std::uint8_t> water_mask;
  // The sea floor's depth in metres (positive down) per cell, [y][x]: ROMS `h`, or a variable with
  // standard_name sea_floor_depth_below_sea_level; NaN where the file has none. Empty when the
  // file carries no bathymetry (sea_floor.h then reads the floor from the deepest water level).
  std::vector<float> floor_depth_m;

  std::size_t n_depth() const { return depth_m.size(); }
  std::size_t n_time() const { return time_unix_s.size(); }

  // Index into lon_deg / lat_deg.
  std::size_t CellIndex(std::size_t y, std::size_t x) const { return y * n_x + x; }
  // Index into u_mps / v_mps.
  std::size_t Index(std::size_t t, std::size_t k, std::size_t y, std::size_t x) const {
    return ((t * n_depth() + k) * n_y + y) * n_x + x;
  }
  // Index into water_mask.
  std::size_t MaskIndex(std::size_t k, std::size_t y, std::size_t x) const {
    return (k * n_y + y) * n_x + x;
  }
  bool IsWater(std::size_t k, std::size_t y, std::size_t x) const {
    return water_mask[MaskIndex(k, y, x)] != 0;
  }
  // Heap bytes held by the axes and arrays (for the byte-bounded forecast cache).
  std::size_t BytesHeld() const;
};

}  // namespace zermelo::core
