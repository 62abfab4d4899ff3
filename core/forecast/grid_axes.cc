#include "core/forecast/grid_axes.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <string>
#include <string_view>

#include "core/common/format.h"
#include "core/common/status_macros.h"
#include "core/forecast/cf_time.h"

namespace zermelo::core {
namespace {

enum class AxisRole { kUnknown, kLon, kLat, kDepth, kTime, kProjected };

std::string Lower(std::string s) {
  for (char& c : s) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return s;
}

bool OneOf(const std::string& s, std::initializer_list<std::string_view> options) {
  return std::find(options.begin(), options.end(), s) != options.end();
}

bool IsLonUnits(const std::string& u) {
  return OneOf(u, {"degrees_east", "degree_east", "degrees_e", "degree_e", "degreese", "degreee"});
}
bool IsLatUnits(const std::string& u) {
  return OneOf(u,
               {"degrees_north", "degree_north", "degrees_n", "degree_n", "degreesn", "degreen"});
}
bool IsLengthUnits(const std::string& u) {
  return OneOf(u, {"m", "km", "meter", "meters", "metre", "metres"});
}

// What a dimension is, from its 1-D coordinate variable.
AxisRole Classify(const NcFile& file, int dimid) {
  const auto var = file.CoordinateVariable(dimid);
  if (!var) return AxisRole::kUnknown;
  const std::string sn = Lower(file.TextAttribute(*var, "standard_name").value_or(""));
  const std::string units = Lower(file.TextAttribute(*var, "units").value_or(""));
  const std::string axis = Lower(file.TextAttribute(*var, "axis").value_or(""));
  const std::string name = Lower(file.DimName(dimid));
  if (OneOf(sn, {"projection_x_coordinate", "projection_y_coordinate", "grid_longitude",
                 "grid_latitude"})) {
    return AxisRole::kProjected;
  }
  if (sn == "longitude" || IsLonUnits(units)) return AxisRole::kLon;
  if (sn == "latitude" || IsLatUnits(units)) return AxisRole::kLat;
  if (sn == "time" || axis == "t" || units.find(" since ") != std::string::npos) {
    return AxisRole::kTime;
  }
  if (OneOf(sn, {"depth", "height", "altitude"}) || axis == "z" ||
      file.TextAttribute(*var, "positive")) {
    return AxisRole::kDepth;
  }
  if ((axis == "x" || axis == "y" || name == "x" || name == "y") && IsLengthUnits(units)) {
    return AxisRole::kProjected;
  }
  if (axis == "x" || OneOf(name, {"lon", "longitude", "nav_lon"})) return AxisRole::kLon;
  if (axis == "y" || OneOf(name, {"lat", "latitude", "nav_lat"})) return AxisRole::kLat;
  if (OneOf(name, {"time", "ocean_time", "t"})) return AxisRole::kTime;
  if (OneOf(name, {"depth", "deptht", "depthu", "depthv", "z", "lev", "level"})) {
    return AxisRole::kDepth;
  }
  return AxisRole::kUnknown;
}

Status NotYetSupported(const NcFile& file, const std::string& what) {
  return FailedPrecondition(file.name() + ": " + what +
                            " is not supported by ReadForecast, which handles regular lon/lat "
                            "grids only: use ReadCurvilinearForecast");
}

// Explains why the horizontal dimensions of `varid` are not a regular lon/lat grid.
Status UnsupportedGrid(const NcFile& file, int varid) {
  for (int id = 0; id < file.NumVariables(); ++id) {
    const auto mapping = file.TextAttribute(id, "grid_mapping_name");
    if (mapping && *mapping != "latitude_longitude") {
      return NotYetSupported(file, "projected grid (grid_mapping_name '" + *mapping + "')");
    }
  }
  for (int id = 0; id < file.NumVariables(); ++id) {
    const std::string sn = file.TextAttribute(id, "standard_name").value_or("");
    const std::string units = Lower(file.TextAttribute(id, "units").value_or(""));
    if (file.VariableDims(id).size() == 2 && (sn == "longitude" || IsLonUnits(units))) {
      return NotYetSupported(file,
                             "curvilinear grid (2-D longitude '" + file.VariableName(id) + "')");
    }
  }
  return file.Error("the horizontal dimensions of '" + file.VariableName(varid) +
                    "' have no 1-D longitude/latitude coordinate variables");
}

// Sorts `raw` into an increasing axis; INVALID_ARGUMENT unless the file's order was monotonic
// (before any longitude wrap) and the values are finite and distinct.
Result<OrderedAxis> Order(const NcFile& file, const std::string& name,
                          const std::vector<double>& file_values, std::vector<double> raw) {
  const bool increasing = std::is_sorted(file_values.begin(), file_values.end());
  const bool decreasing = std::is_sorted(file_values.rbegin(), file_values.rend());
  if (!increasing && !decreasing) return file.Error("axis '" + name + "' is not monotonic");
  OrderedAxis axis;
  axis.source.resize(raw.size());
  std::iota(axis.source.begin(), axis.source.end(), std::size_t{0});
  std::stable_sort(axis.source.begin(), axis.source.end(),
                   [&raw](std::size_t a, std::size_t b) { return raw[a] < raw[b]; });
  for (std::size_t i : axis.source) axis.values.push_back(raw[i]);
  for (std::size_t i = 0; i < axis.values.size(); ++i) {
    if (!std::isfinite(axis.values[i]) || (i > 0 && axis.values[i] <= axis.values[i - 1])) {
      return file.Error("axis '" + name + "' has repeated or non-finite values");
    }
  }
  return axis;
}

Result<OrderedAxis> ReadLongitude(const NcFile& file, int dimid) {
  const int var = *file.CoordinateVariable(dimid);
  ASSIGN_OR_RETURN(auto values, file.ReadAxis(var));
  std::vector<double> wrapped = values;
  const auto [min_it, max_it] = std::minmax_element(wrapped.begin(), wrapped.end());
  if (*max_it - *min_it > 360.0 || *min_it < -360.0 || *max_it > 360.0) {
    return file.Error("longitude '" + file.VariableName(var) + "' is outside -360..360");
  }
  for (double& lon : wrapped) {
    if (lon > 180.0) lon -= 360.0;
    if (lon < -180.0) lon += 360.0;
  }
  return Order(file, file.VariableName(var), values, std::move(wrapped));
}

Result<OrderedAxis> ReadLatitude(const NcFile& file, int dimid) {
  const int var = *file.CoordinateVariable(dimid);
  ASSIGN_OR_RETURN(auto values, file.ReadAxis(var));
  for (double lat : values) {
    if (!(lat >= -90.0 && lat <= 90.0)) {
      return file.Error("latitude '" + file.VariableName(var) + "' is outside -90..90");
    }
  }
  return Order(file, file.VariableName(var), values, values);
}

}  // namespace

Result<OrderedAxis> ReadDepthAxis(const NcFile& file, int dimid) {
  const int var = *file.CoordinateVariable(dimid);
  const std::string name = file.VariableName(var);
  const std::string units = Lower(file.TextAttribute(var, "units").value_or("m"));
  if (!OneOf(units, {"m", "meter", "meters", "metre", "metres"})) {
    return file.Error("depth '" + name + "' has units '" + units + "' (expected metres)");
  }
  const std::string sn = file.TextAttribute(var, "standard_name").value_or("");
  const bool default_up = sn == "height" || sn == "altitude";
  const std::string positive =
      Lower(file.TextAttribute(var, "positive").value_or(default_up ? "up" : "down"));
  if (positive != "up" && positive != "down") {
    return file.Error("depth '" + name + "' has positive = '" + positive + "'");
  }
  ASSIGN_OR_RETURN(auto values, file.ReadAxis(var));
  std::vector<double> down = values;
  if (positive == "up") {
    for (double& z : down) z = -z;
  }
  return Order(file, name, values, std::move(down));
}

Result<OrderedAxis> ReadTimeAxis(const NcFile& file, int dimid) {
  const int var = *file.CoordinateVariable(dimid);
  const std::string name = file.VariableName(var);
  const auto units = file.TextAttribute(var, "units");
  if (!units) return file.Error("time '" + name + "' has no units attribute");
  const auto parsed =
      ParseCfTimeUnits(name, *units, file.TextAttribute(var, "calendar").value_or(""));
  if (!parsed.ok()) return file.Error(parsed.status().message());
  ASSIGN_OR_RETURN(auto values, file.ReadAxis(var));
  std::vector<double> unix_s = values;
  for (std::size_t i = 0; i < unix_s.size(); ++i) {
    unix_s[i] = parsed->ToUnixSeconds(unix_s[i]);
    // Forecasts are of the modern ocean; times far outside it are corrupt or mis-unitted, and
    // past +-1e300 s they overflow every conversion to a calendar time downstream.
    if (!(unix_s[i] >= kEarliestForecastUnixS && unix_s[i] < kLatestForecastUnixS)) {
      return file.Error("time '" + name + "' value " + FormatNumber(values[i]) + " (index " +
                        std::to_string(i) + ", units '" + *units +
                        "') is outside the years 1900 to 2199 that a forecast may cover");
    }
  }
  return Order(file, name, values, std::move(unix_s));
}

namespace {

std::string DimList(const NcFile& file, const std::vector<int>& dims) {
  std::string list;
  for (int d : dims) list += (list.empty() ? "" : ", ") + file.DimName(d);
  return "(" + list + ")";
}

// Checks the (time, [depth], lat, lon) layout; OK with has_depth set, or the reason.
Status CheckLayout(const NcFile& file, int varid, const std::vector<AxisRole>& roles,
                   bool& has_depth) {
  const std::size_t n = roles.size();
  const std::string where =
      "'" + file.VariableName(varid) + "' " + DimList(file, file.VariableDims(varid));
  if (n < 2 || roles[n - 1] != AxisRole::kLon || roles[n - 2] != AxisRole::kLat) {
    return file.Error("dimensions of " + where + " do not end in (latitude, longitude)");
  }
  if (n == 2 || roles[0] != AxisRole::kTime) {
    return file.Error("variable " + where + " has no leading time dimension");
  }
  has_depth = n == 4;
  if (n > 4 || (has_depth && roles[1] != AxisRole::kDepth)) {
    return file.Error("dimensions of " + where + " are not (time, depth, latitude, longitude)");
  }
  return OkStatus();
}

}  // namespace

Result<GridAxes> ReadGridAxes(const NcFile& file, int varid) {
  GridAxes grid;
  grid.dims = file.VariableDims(varid);
  std::vector<AxisRole> roles;
  roles.reserve(grid.dims.size());
  for (int d : grid.dims) roles.push_back(Classify(file, d));
  const std::size_t n = roles.size();
  if (n >= 2 && (roles[n - 1] == AxisRole::kUnknown || roles[n - 1] == AxisRole::kProjected ||
                 roles[n - 2] == AxisRole::kUnknown || roles[n - 2] == AxisRole::kProjected)) {
    return UnsupportedGrid(file, varid);
  }
  RETURN_IF_ERROR(CheckLayout(file, varid, roles, grid.has_depth));
  ASSIGN_OR_RETURN(auto lon, ReadLongitude(file, grid.dims[n - 1]));
  ASSIGN_OR_RETURN(auto lat, ReadLatitude(file, grid.dims[n - 2]));
  ASSIGN_OR_RETURN(auto time, ReadTimeAxis(file, grid.dims[0]));
  grid.lon_deg = std::move(lon);
  grid.lat_deg = std::move(lat);
  grid.time_unix_s = std::move(time);
  grid.depth_m = OrderedAxis{{0.0}, {0}};
  if (grid.has_depth) {
    ASSIGN_OR_RETURN(auto depth, ReadDepthAxis(file, grid.dims[1]));
    grid.depth_m = std::move(depth);
  }
  return grid;
}

}  // namespace zermelo::core
