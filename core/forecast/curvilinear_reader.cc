#include "core/forecast/curvilinear_reader.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <limits>
#include <new>
#include <numbers>
#include <numeric>
#include <optional>
#include <utility>
#include <vector>

#include "core/common/format.h"
#include "core/common/status_macros.h"
#include "core/forecast/decoded_size.h"
#include "core/forecast/decoder.h"
#include "core/forecast/grid_axes.h"
#include "core/forecast/grid_projection.h"
#include "core/forecast/nc_file.h"
#include "core/forecast/read_guarded.h"
#include "core/forecast/reference_time.h"
#include "core/forecast/roms_vertical.h"
#include "core/forecast/sea_floor_variable.h"
#include "core/forecast/velocity_bound.h"
#include "core/forecast/velocity_variables.h"
#include "core/forecast/water_mask.h"

namespace zermelo::core {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

enum class Staggering { kRomsCGrid, kCollocated };

// Where u, v and the cell centres are, in array shapes.
struct Layout {
  Staggering staggering = Staggering::kCollocated;
  std::size_t n_y = 0;  // cell centres (rho points)
  std::size_t n_x = 0;
  std::size_t u_ny = 0;
  std::size_t u_nx = 0;
  std::size_t v_ny = 0;
  std::size_t v_nx = 0;
  int lon_id = -1;
  int lat_id = -1;
};

std::string Shape(std::size_t n_y, std::size_t n_x) {
  return "(" + std::to_string(n_y) + ", " + std::to_string(n_x) + ")";
}

// The whole of a 2-D variable of shape (n_y, n_x), unpacked; NaN where there is no data.
Result<std::vector<double>> ReadDecoded(const NcFile& file, int varid, std::size_t n_y,
                                        std::size_t n_x) {
  const std::vector<int> dims = file.VariableDims(varid);
  if (dims.size() != 2 || file.DimLength(dims[0]) != n_y || file.DimLength(dims[1]) != n_x ||
      !file.IsNumeric(varid)) {
    return file.Error("'" + file.VariableName(varid) + "' is not a numeric " + Shape(n_y, n_x) +
                      " array");
  }
  std::vector<double> values(n_y * n_x);
  RETURN_IF_ERROR(file.ReadRaw(varid, {0, 0}, {n_y, n_x}, values.data()));
  const Decoder decoder = MakeDecoder(file, varid);
  for (double& v : values) v = decoder.DecodeDouble(v);
  return values;
}

Result<std::vector<double>> ReadFinite(const NcFile& file, int varid, std::size_t n_y,
                                       std::size_t n_x) {
  ASSIGN_OR_RETURN(auto values, ReadDecoded(file, varid, n_y, n_x));
  if (!std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); })) {
    return file.Error("'" + file.VariableName(varid) + "' has missing or non-finite values");
  }
  return values;
}

// 1 = water. An absent mask is all water; packed masks are rounded, no data is land.
Result<std::vector<std::uint8_t>> ReadMask(const NcFile& file, const std::string& name,
                                           std::size_t n_y, std::size_t n_x) {
  std::vector<std::uint8_t> mask(n_y * n_x, 1);
  const auto varid = file.FindVariable(name);
  if (!varid) return mask;
  ASSIGN_OR_RETURN(auto values, ReadDecoded(file, *varid, n_y, n_x));
  for (std::size_t n = 0; n < mask.size(); ++n) {
    mask[n] = std::isfinite(values[n]) && std::lround(values[n]) != 0 ? 1 : 0;
  }
  return mask;
}

// The 2-D variable on exactly `dims` whose standard_name or units say longitude (or latitude).
std::optional<int> Find2dCoordinate(const NcFile& file, const std::vector<int>& dims, bool lon) {
  for (int id = 0; id < file.NumVariables(); ++id) {
    if (file.VariableDims(id) != dims || !file.IsNumeric(id)) continue;
    const std::string sn = file.TextAttribute(id, "standard_name").value_or("");
    const std::string units = file.TextAttribute(id, "units").value_or("");
    if (lon ? (sn == "longitude" || units == "degrees_east" || units == "degree_east")
            : (sn == "latitude" || units == "degrees_north" || units == "degree_north")) {
      return id;
    }
  }
  return std::nullopt;
}

std::vector<std::string> LastTwoDimNames(const NcFile& file, const std::vector<int>& dims) {
  return {file.DimName(dims[dims.size() - 2]), file.DimName(dims[dims.size() - 1])};
}

Result<Layout> DetectLayout(const NcFile& file, const VelocityVariables& vars) {
  const std::vector<int> u_dims = file.VariableDims(vars.u_id);
  const std::vector<int> v_dims = file.VariableDims(vars.v_id);
  if (u_dims.size() < 3 || u_dims.size() > 4 || v_dims.size() != u_dims.size()) {
    return file.Error("velocity '" + vars.u_name + "'/'" + vars.v_name +
                      "' are not (time, [level], y, x) arrays of the same rank");
  }
  Layout layout;
  layout.u_ny = file.DimLength(u_dims[u_dims.size() - 2]);
  layout.u_nx = file.DimLength(u_dims.back());
  layout.v_ny = file.DimLength(v_dims[v_dims.size() - 2]);
  layout.v_nx = file.DimLength(v_dims.back());
  const auto lon_rho = file.FindVariable("lon_rho");
  const auto lat_rho = file.FindVariable("lat_rho");
  const bool roms = LastTwoDimNames(file, u_dims) == std::vector<std::string>{"eta_u", "xi_u"} &&
                    LastTwoDimNames(file, v_dims) == std::vector<std::string>{"eta_v", "xi_v"};
  if (roms) {
    if (!lon_rho || !lat_rho || file.VariableDims(*lon_rho).size() != 2) {
      return FailedPrecondition(file.name() + ": ROMS C-grid velocity without 2-D lon_rho/lat_rho");
    }
    const std::vector<int> rho_dims = file.VariableDims(*lon_rho);
    layout.staggering = Staggering::kRomsCGrid;
    layout.n_y = file.DimLength(rho_dims[0]);
    layout.n_x = file.DimLength(rho_dims[1]);
    layout.lon_id = *lon_rho;
    layout.lat_id = *lat_rho;
    return layout;
  }
  const std::vector<int> horizontal(u_dims.end() - 2, u_dims.end());
  const auto lon = Find2dCoordinate(file, horizontal, true);
  const auto lat = Find2dCoordinate(file, horizontal, false);
  if (u_dims != v_dims || !lon || !lat) {
    return FailedPrecondition(
        file.name() + ": '" + vars.u_name +
        "' is neither on a ROMS C-grid nor on 2-D longitude/latitude (for regular lon/lat grids "
        "use ReadForecast)");
  }
  layout.n_y = layout.u_ny;
  layout.n_x = layout.u_nx;
  layout.lon_id = *lon;
  layout.lat_id = *lat;
  return layout;
}

// ROMS sigma (s-coordinate) levels: the vertical grid, the bathymetry at the cell centres and the
// free surface, from which each column's rho levels are resampled to fixed depths.
struct Sigma {
  RomsSigmaGrid grid;
  std::vector<double> h_m;     // [y][x], NaN where the file has no value
  std::optional<int> zeta_id;  // (time, eta_rho, xi_rho); absent: zeta = 0
  std::size_t n_levels = 0;    // s_rho levels in the file
};

struct Vertical {
  OrderedAxis depth_m{{0.0}, {0}};  // for sigma files: the fixed levels, source unused
  std::optional<Sigma> sigma;
};

// A variable that the sigma-to-depth conversion needs, or FAILED_PRECONDITION naming it.
Result<int> RequireSigmaVariable(const NcFile& file, const std::string& name) {
  const auto id = file.FindVariable(name);
  if (!id) {
    return FailedPrecondition(file.name() + ": ROMS sigma levels (s_rho) cannot be converted to " +
                              "depths: the file has no '" + name + "' variable");
  }
  return *id;
}

// A numeric scalar variable, unpacked with scale_factor/add_offset (ROMS packs even hc).
Result<double> ReadScalar(const NcFile& file, int varid) {
  if (!file.VariableDims(varid).empty() || !file.IsNumeric(varid)) {
    return file.Error("'" + file.VariableName(varid) + "' is not a numeric scalar");
  }
  double raw = 0.0;
  RETURN_IF_ERROR(file.ReadRaw(varid, {}, {}, &raw));
  const double value = raw * file.NumberAttribute(varid, "scale_factor").value_or(1.0) +
                       file.NumberAttribute(varid, "add_offset").value_or(0.0);
  if (!std::isfinite(value)) return file.Error("'" + file.VariableName(varid) + "' is not finite");
  return value;
}

Result<Sigma> ReadSigma(const NcFile& file, int s_rho_id, const Layout& layout) {
  Sigma sigma;
  ASSIGN_OR_RETURN(auto s_rho, file.ReadAxis(s_rho_id));
  sigma.grid.s_rho = std::move(s_rho);
  sigma.n_levels = sigma.grid.s_rho.size();
  ASSIGN_OR_RETURN(auto cs_r_id, RequireSigmaVariable(file, "Cs_r"));
  if (file.VariableDims(cs_r_id) != file.VariableDims(s_rho_id)) {
    return file.Error("'Cs_r' is not on the s_rho dimension");
  }
  // ReadAxis unpacks without valid_min/valid_max: Nordic's Cs_r gives them (-1, 0) in unpacked
  // units on packed shorts, so applying them to the raw values would reject every level.
  ASSIGN_OR_RETURN(auto cs_r, file.ReadAxis(cs_r_id));
  sigma.grid.cs_r = std::move(cs_r);
  ASSIGN_OR_RETURN(auto hc_id, RequireSigmaVariable(file, "hc"));
  ASSIGN_OR_RETURN(auto hc, ReadScalar(file, hc_id));
  sigma.grid.hc_m = hc;
  ASSIGN_OR_RETURN(auto vtransform_id, RequireSigmaVariable(file, "Vtransform"));
  ASSIGN_OR_RETURN(auto vtransform, ReadScalar(file, vtransform_id));
  sigma.grid.vtransform = static_cast<int>(std::lround(vtransform));
  if (Status s = ValidateRomsSigmaGrid(sigma.grid); !s.ok()) {
    return Status(s.code(), file.name() + ": " + s.message());
  }
  // CF names the transform too (ocean_s_coordinate_g1 is Vtransform 1, _g2 is 2): a file whose
  // two statements disagree cannot be trusted either way.
  const std::string sn = file.TextAttribute(s_rho_id, "standard_name").value_or("");
  const int vt = sigma.grid.vtransform;
  if ((sn == "ocean_s_coordinate_g1" && vt != 1) || (sn == "ocean_s_coordinate_g2" && vt != 2)) {
    return file.Error("s_rho standard_name '" + sn + "' contradicts Vtransform " +
                      std::to_string(vt));
  }
  ASSIGN_OR_RETURN(auto h_id, RequireSigmaVariable(file, "h"));
  ASSIGN_OR_RETURN(auto h, ReadDecoded(file, h_id, layout.n_y, layout.n_x));
  // A deeper h than any ocean is corrupt, and the fixed levels made down to it (every 500 m past
  // the glider's levels) would be counted by the billion.
  RETURN_IF_ERROR(CheckSeaFloorDepths(file, "h", h));
  sigma.h_m = std::move(h);
  sigma.zeta_id = file.FindVariable("zeta");
  return sigma;
}

Result<Vertical> ReadVertical(const NcFile& file, const VelocityVariables& vars,
                              const Layout& layout) {
  const std::vector<int> u_dims = file.VariableDims(vars.u_id);
  const std::vector<int> v_dims = file.VariableDims(vars.v_id);
  Vertical vertical;
  if (u_dims.size() == 3) return vertical;
  if (u_dims[1] != v_dims[1]) {
    return file.Error("'" + vars.u_name + "' and '" + vars.v_name + "' have different levels");
  }
  const auto var = file.CoordinateVariable(u_dims[1]);
  if (!var) return file.Error("level dimension '" + file.DimName(u_dims[1]) + "' has no values");
  const std::string sn = file.TextAttribute(*var, "standard_name").value_or("");
  if (sn.starts_with("ocean_s_coordinate") || file.DimName(u_dims[1]) == "s_rho") {
    ASSIGN_OR_RETURN(auto sigma, ReadSigma(file, *var, layout));
    vertical.sigma = std::move(sigma);
    return vertical;
  }
  ASSIGN_OR_RETURN(auto depth, ReadDepthAxis(file, u_dims[1]));
  vertical.depth_m = std::move(depth);
  return vertical;
}

// INVALID_ARGUMENT if a cell's file lon/lat lies more than one grid spacing from where the grid
// mapping puts its x/y coordinates: then they describe different grids (a wrong lon_0, km read as
// m, a different projection). Not tighter: Arctic20_1to5Feb_2016.nc, whose
// proj4_string says R = 6371 km, has longitude/latitude made with R = 6367 km and shifted by
// (-9, -13) km, up to 17.8 km (0.89 cells) away (NetcdfCurvilinearTest measures this).
Status CheckCellPositions(const NcFile& file, const ProjectedGrid& grid, int mapping_id,
                          const std::vector<double>& lon_deg, const std::vector<double>& lat_deg) {
  const std::size_t n_x = grid.x_m.size();
  const std::size_t n_y = grid.y_m.size();
  if (lon_deg.size() != n_x * n_y) {
    return file.Error("the x/y coordinates of grid mapping '" + file.VariableName(mapping_id) +
                      "' do not match the longitude/latitude arrays in size");
  }
  const auto spacing = [](const std::vector<double>& axis) {
    return axis.size() < 2 ? std::numeric_limits<double>::infinity() : std::abs(axis[1] - axis[0]);
  };
  const double tolerance_m = std::min(spacing(grid.x_m), spacing(grid.y_m));
  for (std::size_t y = 0; y < n_y; ++y) {
    for (std::size_t x = 0; x < n_x; ++x) {
      const auto projected = grid.projection.ToLonLat({grid.x_m[x], grid.y_m[y]});
      if (!projected.ok()) return file.Error(projected.status().message());
      const LonLatDeg in_file{lon_deg[y * n_x + x], lat_deg[y * n_x + x]};
      const double distance_m = grid.projection.DistanceM(in_file, *projected);
      if (!(distance_m <= tolerance_m)) {
        return file.Error("cell (y " + std::to_string(y) + ", x " + std::to_string(x) +
                          ") is at (lon, lat) (" + FormatNumber(in_file.lon_deg) + ", " +
                          FormatNumber(in_file.lat_deg) + ") in the file but at (" +
                          FormatNumber(projected->lon_deg) + ", " +
                          FormatNumber(projected->lat_deg) + ") by grid mapping '" +
                          file.VariableName(mapping_id) + "' (" + grid.definition + "), " +
                          FormatNumber(std::round(distance_m)) +
                          " m apart, more than one grid spacing: the coordinates and the "
                          "projection disagree");
      }
    }
  }
  return OkStatus();
}

// The angle (radians, counter-clockwise from east) of the grid x axis at each cell centre.
Result<std::vector<double>> ReadRotation(const NcFile& file, const VelocityVariables& vars,
                                         const Layout& layout, const std::vector<double>& lon_deg,
                                         const std::vector<double>& lat_deg) {
  const bool grid_relative = vars.grid_relative || layout.staggering == Staggering::kRomsCGrid;
  if (!grid_relative) return std::vector<double>(lon_deg.size(), 0.0);
  if (const auto angle = file.FindVariable("angle");
      angle && file.VariableDims(*angle) == file.VariableDims(layout.lon_id)) {
    ASSIGN_OR_RETURN(auto values, ReadFinite(file, *angle, layout.n_y, layout.n_x));
    const std::string units = file.TextAttribute(*angle, "units").value_or("radians");
    if (units.starts_with("degree")) {
      for (double& a : values) a *= kDegToRad;
    } else if (!units.starts_with("radian")) {
      return file.Error("'angle' has units '" + units + "' (expected radians or degrees)");
    }
    return values;
  }
  const auto mapping_name = file.TextAttribute(vars.u_id, "grid_mapping");
  // A plain int (-1: none) rather than an optional: gcc 12 at -O2 warns falsely that the
  // optional's value may be used uninitialised once CheckCellPositions is inlined.
  int mapping_id = -1;
  if (mapping_name) mapping_id = file.FindVariable(*mapping_name).value_or(-1);
  const std::vector<int> dims = file.VariableDims(vars.u_id);
  const auto x_var = file.CoordinateVariable(dims.back());
  const auto y_var = file.CoordinateVariable(dims[dims.size() - 2]);
  if (mapping_id < 0 || !x_var || !y_var || layout.staggering != Staggering::kCollocated) {
    return FailedPrecondition(
        file.name() + ": velocity '" + vars.u_name +
        "' is grid-relative (x/y) but the file has no 'angle' variable, nor a grid_mapping "
        "variable with 1-D x/y coordinates to derive the rotation from");
  }
  ASSIGN_OR_RETURN(auto grid, ReadProjectedGrid(file, mapping_id, *x_var, *y_var));
  RETURN_IF_ERROR(CheckCellPositions(file, grid, mapping_id, lon_deg, lat_deg));
  // The x axis direction where the data say the cell is (the file's lon/lat, which the reader
  // keeps), so that beta and the stored position agree even where the file's coordinates are
  // offset from its projection.
  std::vector<double> beta(lon_deg.size());
  for (std::size_t n = 0; n < beta.size(); ++n) {
    const auto angle = grid.projection.XAxisAngleRad(LonLatDeg{lon_deg[n], lat_deg[n]});
    if (!angle.ok()) {
      return file.Error("grid mapping '" + *mapping_name + "': " + angle.status().message());
    }
    beta[n] = *angle;
  }
  return beta;
}

// `n_k` (y, x) slabs of a velocity variable at file time index t from level index k on,
// unpacked, [level][y][x]; 3-D variables have one level.
Status ReadSlab(const NcFile& file, int varid, std::size_t t, std::size_t k, std::size_t n_y,
                std::size_t n_x, std::vector<double>& out, std::size_t n_k = 1) {
  const std::size_t rank = file.VariableDims(varid).size();
  std::vector<std::size_t> start(rank, 0);
  std::vector<std::size_t> count(rank, 1);
  start[0] = t;
  const std::size_t levels = rank == 4 ? n_k : 1;
  if (rank == 4) {
    start[1] = k;
    count[1] = levels;
  }
  count[rank - 2] = n_y;
  count[rank - 1] = n_x;
  out.resize(levels * n_y * n_x);
  RETURN_IF_ERROR(file.ReadRaw(varid, start, count, out.data()));
  const Decoder decoder = MakeDecoder(file, varid);
  for (double& v : out) v = decoder.DecodeDouble(v);
  return OkStatus();
}

// Grid-relative (u, v) at cell centre (y, x) from the slabs; NaN when the cell is land.
struct CentreVelocity {
  const Layout& layout;
  const std::vector<std::uint8_t>& mask_rho;
  const std::vector<std::uint8_t>& mask_u;
  const std::vector<std::uint8_t>& mask_v;

  std::pair<double, double> At(const std::vector<double>& u, const std::vector<double>& v,
                               std::size_t y, std::size_t x) const {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const Layout& l = layout;
    if (l.staggering == Staggering::kCollocated) return {u[y * l.n_x + x], v[y * l.n_x + x]};
    if (mask_rho[y * l.n_x + x] == 0) return {nan, nan};
    // A land u/v point is a closed wall (no flow through it); a missing neighbour is unknown.
    const auto u_at = [&](std::size_t yy, std::size_t xx) {
      return mask_u[yy * l.u_nx + xx] == 0 ? 0.0 : u[yy * l.u_nx + xx];
    };
    const auto v_at = [&](std::size_t yy, std::size_t xx) {
      return mask_v[yy * l.v_nx + xx] == 0 ? 0.0 : v[yy * l.v_nx + xx];
    };
    const bool has_u = x >= 1 && x < l.u_nx && y < l.u_ny;
    const bool has_v = y >= 1 && y < l.v_ny && x < l.v_nx;
    if (!has_u || !has_v) return {nan, nan};
    return {0.5 * (u_at(y, x - 1) + u_at(y, x)), 0.5 * (v_at(y - 1, x) + v_at(y, x))};
  }
};

// The decoded size with `n_depth` levels (the file's own before the sigma levels are known).
Status CheckSize(const NcFile& file, const VelocityVariables& vars, const Layout& layout,
                 std::size_t n_depth, std::size_t max_bytes) {
  GridShape shape;
  shape.n_time = file.DimLength(file.VariableDims(vars.u_id)[0]);
  shape.n_depth = n_depth;
  shape.n_y = layout.n_y;
  shape.n_x = layout.n_x;
  shape.curvilinear = true;
  return CheckDecodedBytes(file, shape, max_bytes);
}

// The axis caps of u, v and the cell positions, then the size with the file's levels.
Status CheckHeaderSize(const NcFile& file, const VelocityVariables& vars, const Layout& layout,
                       std::size_t max_bytes) {
  for (const int id : {vars.u_id, vars.v_id, layout.lon_id, layout.lat_id}) {
    RETURN_IF_ERROR(CheckAxisLengths(file, id));
  }
  const std::vector<int> dims = file.VariableDims(vars.u_id);
  const std::size_t levels = dims.size() == 4 ? file.DimLength(dims[1]) : 1;
  return CheckSize(file, vars, layout, levels, max_bytes);
}

// ReadCurvilinearForecast's body, for a file opened from a path or from memory.
// The bathymetry at the cell centres (sea_floor_variable.h): sigma's h, else the file's own
// variable; empty when the file has none.
Result<std::vector<float>> ReadCellFloor(const NcFile& file, const Layout& layout,
                                         const Sigma* sigma) {
  if (sigma != nullptr) return std::vector<float>(sigma->h_m.begin(), sigma->h_m.end());
  const std::vector<int> dims = file.VariableDims(layout.lon_id);
  const auto varid =
      FindSeaFloorVariable(file, dims[0], dims[1], layout.staggering == Staggering::kRomsCGrid);
  if (!varid) return std::vector<float>{};
  std::vector<std::size_t> rows(layout.n_y);
  std::vector<std::size_t> cols(layout.n_x);
  std::iota(rows.begin(), rows.end(), std::size_t{0});
  std::iota(cols.begin(), cols.end(), std::size_t{0});
  return ReadSeaFloor(file, *varid, rows, cols);
}

Result<CurvilinearForecastData> ReadOpened(const Result<NcFile>& file, const ReadOptions& options) {
  RETURN_IF_ERROR(file);
  ASSIGN_OR_RETURN(auto vars, FindVelocityVariables(*file, options.u_variable, options.v_variable));
  ASSIGN_OR_RETURN(auto layout, DetectLayout(*file, vars));
  const Layout& l = layout;
  RETURN_IF_ERROR(CheckHeaderSize(*file, vars, l, options.max_bytes));
  ASSIGN_OR_RETURN(auto lon, ReadFinite(*file, l.lon_id, l.n_y, l.n_x));
  ASSIGN_OR_RETURN(auto lat, ReadFinite(*file, l.lat_id, l.n_y, l.n_x));
  // The regular reader's bounds (grid_axes.cc): a fuzzed file held latitudes of 1e175.
  if (!std::all_of(lon.begin(), lon.end(), [](double x) { return std::fabs(x) <= 360.0; })) {
    return file->Error("longitude '" + file->VariableName(l.lon_id) + "' is outside -360..360");
  }
  if (!std::all_of(lat.begin(), lat.end(), [](double y) { return std::fabs(y) <= 90.0; })) {
    return file->Error("latitude '" + file->VariableName(l.lat_id) + "' is outside -90..90");
  }
  for (double& x : lon) x = std::remainder(x, 360.0);  // to -180..180
  ASSIGN_OR_RETURN(auto beta, ReadRotation(*file, vars, l, lon, lat));
  const int time_dim = file->VariableDims(vars.u_id)[0];
  if (!file->CoordinateVariable(time_dim) || file->VariableDims(vars.v_id)[0] != time_dim) {
    return file->Error("'" + vars.u_name + "' has no leading time dimension shared with '" +
                       vars.v_name + "'");
  }
  ASSIGN_OR_RETURN(auto time, ReadTimeAxis(*file, time_dim));
  ASSIGN_OR_RETURN(auto vertical, ReadVertical(*file, vars, l));
  const bool roms = l.staggering == Staggering::kRomsCGrid;
  ASSIGN_OR_RETURN(auto mask_rho, ReadMask(*file, roms ? "mask_rho" : "", l.n_y, l.n_x));
  ASSIGN_OR_RETURN(auto mask_u, ReadMask(*file, roms ? "mask_u" : "", l.u_ny, l.u_nx));
  ASSIGN_OR_RETURN(auto mask_v, ReadMask(*file, roms ? "mask_v" : "", l.v_ny, l.v_nx));

  CurvilinearForecastData data;
  data.path = file->name();
  data.u_variable = vars.u_name;
  data.v_variable = vars.v_name;
  data.n_x = l.n_x;
  data.n_y = l.n_y;
  data.lon_deg = std::move(lon);
  data.lat_deg = std::move(lat);
  data.time_unix_s = time.values;
  if (!data.time_unix_s.empty()) {
    data.reference = ReadReferenceTime(*file, file->name(), data.time_unix_s.front());
  }
  const Sigma* sigma = vertical.sigma ? &*vertical.sigma : nullptr;
  if (sigma != nullptr) {
    // Fixed levels down to the deepest water column; deeper levels would be land everywhere.
    double max_h_m = 0.0;
    for (std::size_t n = 0; n < sigma->h_m.size(); ++n) {
      if (mask_rho[n] != 0 && std::isfinite(sigma->h_m[n])) {
        max_h_m = std::max(max_h_m, sigma->h_m[n]);
      }
    }
    data.depth_m = GliderDepthLevels(max_h_m);
  } else {
    data.depth_m = vertical.depth_m.values;
  }
  RETURN_IF_ERROR(CheckSize(*file, vars, l, data.n_depth(), options.max_bytes));
  data.u_mps.assign(data.n_time() * data.n_depth() * l.n_y * l.n_x, 0.0F);
  data.v_mps.assign(data.u_mps.size(), 0.0F);
  std::vector<double> cos_beta(beta.size());
  std::vector<double> sin_beta(beta.size());
  for (std::size_t n = 0; n < beta.size(); ++n) {
    cos_beta[n] = std::cos(beta[n]);
    sin_beta[n] = std::sin(beta[n]);
  }
  const CentreVelocity centre{l, mask_rho, mask_u, mask_v};
  std::vector<double> u_slab;
  std::vector<double> v_slab;
  std::vector<double> u_levels;  // sigma files: all levels of one time step
  std::vector<double> v_levels;
  const std::size_t n_cells = l.n_y * l.n_x;
  // East and north velocity at the cell centres from the u_slab and v_slab of one level, written
  // to east[offset + cell] and north[offset + cell].
  const auto to_east_north = [&](std::size_t offset, std::vector<double>& east,
                                 std::vector<double>& north) {
    for (std::size_t y = 0; y < l.n_y; ++y) {
      for (std::size_t x = 0; x < l.n_x; ++x) {
        const auto [u, v] = centre.At(u_slab, v_slab, y, x);
        const std::size_t cell = data.CellIndex(y, x);
        east[offset + cell] = u * cos_beta[cell] - v * sin_beta[cell];
        north[offset + cell] = u * sin_beta[cell] + v * cos_beta[cell];
      }
    }
  };
  std::vector<double> east;
  std::vector<double> north;
  for (std::size_t t = 0; t < data.n_time(); ++t) {
    const std::size_t t_file = time.source[t];
    if (sigma == nullptr) {
      east.resize(n_cells);
      north.resize(n_cells);
      for (std::size_t k = 0; k < data.n_depth(); ++k) {
        const std::size_t k_file = vertical.depth_m.source[k];
        RETURN_IF_ERROR(ReadSlab(*file, vars.u_id, t_file, k_file, l.u_ny, l.u_nx, u_slab));
        RETURN_IF_ERROR(ReadSlab(*file, vars.v_id, t_file, k_file, l.v_ny, l.v_nx, v_slab));
        to_east_north(0, east, north);
        for (std::size_t cell = 0; cell < n_cells; ++cell) {
          data.u_mps[data.Index(t, k, 0, 0) + cell] = static_cast<float>(east[cell]);
          data.v_mps[data.Index(t, k, 0, 0) + cell] = static_cast<float>(north[cell]);
        }
      }
      continue;
    }
    // Sigma: every s_rho level of this time (one read each for u and v: a chunk of Nordic holds
    // one whole time step), [level][y][x], then each column to the fixed depths.
    const std::size_t n_levels = sigma->n_levels;
    RETURN_IF_ERROR(ReadSlab(*file, vars.u_id, t_file, 0, l.u_ny, l.u_nx, u_levels, n_levels));
    RETURN_IF_ERROR(ReadSlab(*file, vars.v_id, t_file, 0, l.v_ny, l.v_nx, v_levels, n_levels));
    east.resize(n_levels * n_cells);
    north.resize(n_levels * n_cells);
    const std::size_t u_cells = l.u_ny * l.u_nx;
    const std::size_t v_cells = l.v_ny * l.v_nx;
    for (std::size_t k = 0; k < n_levels; ++k) {
      const auto u_level = u_levels.begin() + static_cast<std::ptrdiff_t>(k * u_cells);
      const auto v_level = v_levels.begin() + static_cast<std::ptrdiff_t>(k * v_cells);
      u_slab.assign(u_level, u_level + static_cast<std::ptrdiff_t>(u_cells));
      v_slab.assign(v_level, v_level + static_cast<std::ptrdiff_t>(v_cells));
      to_east_north(k * n_cells, east, north);
    }
    std::vector<double> zeta(n_cells, 0.0);
    if (sigma->zeta_id) {
      const std::vector<int> zeta_dims = file->VariableDims(*sigma->zeta_id);
      if (zeta_dims.size() != 3 || zeta_dims[0] != time_dim ||
          file->DimLength(zeta_dims[1]) != l.n_y || file->DimLength(zeta_dims[2]) != l.n_x) {
        return file->Error("'zeta' is not a (time, eta_rho, xi_rho) array on the velocity's time");
      }
      RETURN_IF_ERROR(ReadSlab(*file, *sigma->zeta_id, t_file, 0, l.n_y, l.n_x, zeta));
    }
    std::vector<double> column_east(sigma->n_levels);
    std::vector<double> column_north(sigma->n_levels);
    for (std::size_t cell = 0; cell < n_cells; ++cell) {
      const double h = sigma->h_m[cell];
      const std::vector<double> rho_depth = RomsRhoDepths(sigma->grid, h, zeta[cell]);
      for (std::size_t k = 0; k < sigma->n_levels; ++k) {
        column_east[k] = east[k * n_cells + cell];
        column_north[k] = north[k * n_cells + cell];
      }
      const double floor_m = h + zeta[cell];
      const std::vector<double> e = ResampleColumn(rho_depth, column_east, floor_m, data.depth_m);
      const std::vector<double> n = ResampleColumn(rho_depth, column_north, floor_m, data.depth_m);
      for (std::size_t k = 0; k < data.n_depth(); ++k) {
        data.u_mps[data.Index(t, k, 0, 0) + cell] = static_cast<float>(e[k]);
        data.v_mps[data.Index(t, k, 0, 0) + cell] = static_cast<float>(n[k]);
      }
    }
  }
  // After the rotation, which keeps each vector's length: east/north is what gets planned on.
  if (Status s = CheckVelocityBound(file->name(), data.u_variable, data.u_mps, data.v_variable,
                                    data.v_mps);
      !s.ok()) {
    return s;
  }
  data.water_mask = MaskLandAtAnyTime(data.u_mps, data.v_mps, data.n_depth() * data.n_y * data.n_x);
  ASSIGN_OR_RETURN(auto floor, ReadCellFloor(*file, l, sigma));
  data.floor_depth_m = std::move(floor);
  return data;
}

}  // namespace

Result<CurvilinearForecastData> ReadCurvilinearForecast(const std::string& path,
                                                        const ReadOptions& options) {
  return ReadGuarded(options.source_name.empty() ? path : options.source_name,
                     [&] { return ReadOpened(NcFile::Open(path, options.source_name), options); });
}

Result<CurvilinearForecastData> ReadCurvilinearForecastFromMemory(const std::string& name,
                                                                  std::string_view bytes,
                                                                  const ReadOptions& options) {
  return ReadGuarded(name, [&] { return ReadOpened(NcFile::OpenMemory(name, bytes), options); });
}

}  // namespace zermelo::core
