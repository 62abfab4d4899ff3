#include "core/forecast/netcdf_reader.h"

#include <cmath>
#include <limits>
#include <new>
#include <optional>
#include <utility>
#include <vector>

#include "core/common/status_macros.h"
#include "core/forecast/decoded_size.h"
#include "core/forecast/decoder.h"
#include "core/forecast/grid_axes.h"
#include "core/forecast/nc_file.h"
#include "core/forecast/read_guarded.h"
#include "core/forecast/reference_time.h"
#include "core/forecast/sea_floor_variable.h"
#include "core/forecast/velocity_bound.h"
#include "core/forecast/velocity_variables.h"
#include "core/forecast/water_mask.h"

namespace zermelo::core {
namespace {

Status CheckSameDims(const NcFile& file, const VelocityVariables& vars) {
  if (file.VariableDims(vars.u_id) != file.VariableDims(vars.v_id)) {
    return file.Error("velocity variables '" + vars.u_name + "' and '" + vars.v_name +
                      "' have mismatched dimensions");
  }
  if (!file.IsNumeric(vars.u_id) || !file.IsNumeric(vars.v_id)) {
    return file.Error("velocity variables '" + vars.u_name + "'/'" + vars.v_name +
                      "' are not numeric");
  }
  return OkStatus();
}

// Reads one variable into `out` ([time][depth][lat][lon] in the increasing axis order), one
// (lat, lon) slab at a time so the temporary buffer stays small.
Status ReadComponent(const NcFile& file, int varid, const GridAxes& grid, std::vector<float>& out) {
  const std::size_t n_lon = grid.lon_deg.values.size();
  const std::size_t n_lat = grid.lat_deg.values.size();
  const std::size_t n_depth = grid.depth_m.values.size();
  const std::size_t n_time = grid.time_unix_s.values.size();
  const Decoder decoder = MakeDecoder(file, varid);
  std::vector<double> slab(n_lat * n_lon);
  std::vector<std::size_t> start(grid.dims.size(), 0);
  std::vector<std::size_t> count(grid.dims.size(), 1);
  count[count.size() - 2] = n_lat;
  count[count.size() - 1] = n_lon;
  out.assign(n_time * n_depth * n_lat * n_lon, 0.0F);
  std::size_t index = 0;
  for (std::size_t t = 0; t < n_time; ++t) {
    for (std::size_t k = 0; k < n_depth; ++k) {
      start[0] = grid.time_unix_s.source[t];
      if (grid.has_depth) start[1] = grid.depth_m.source[k];
      RETURN_IF_ERROR(file.ReadRaw(varid, start, count, slab.data()));
      for (std::size_t j = 0; j < n_lat; ++j) {
        const std::size_t row = grid.lat_deg.source[j] * n_lon;
        for (std::size_t i = 0; i < n_lon; ++i) {
          out[index++] = decoder.Decode(slab[row + grid.lon_deg.source[i]]);
        }
      }
    }
  }
  return OkStatus();
}

// The axis caps and the decoded size, from the header: before any axis or array is allocated.
Status CheckSize(const NcFile& file, const VelocityVariables& vars, std::size_t max_bytes) {
  RETURN_IF_ERROR(CheckAxisLengths(file, vars.u_id));
  RETURN_IF_ERROR(CheckAxisLengths(file, vars.v_id));
  const std::vector<int> dims = file.VariableDims(vars.u_id);
  if (dims.size() < 3 || dims.size() > 4) return OkStatus();  // ReadGridAxes explains the layout
  GridShape shape;
  shape.n_time = file.DimLength(dims[0]);
  if (dims.size() == 4) shape.n_depth = file.DimLength(dims[1]);
  shape.n_y = file.DimLength(dims[dims.size() - 2]);
  shape.n_x = file.DimLength(dims.back());
  return CheckDecodedBytes(file, shape, max_bytes);
}

// ReadForecast's body, for a file opened from a path or from memory.
Result<ForecastData> ReadOpened(const Result<NcFile>& file, const ReadOptions& options) {
  RETURN_IF_ERROR(file);
  ASSIGN_OR_RETURN(auto vars, FindVelocityVariables(*file, options.u_variable, options.v_variable));
  RETURN_IF_ERROR(CheckSize(*file, vars, options.max_bytes));
  // First: it explains staggered (C-grid) u/v.
  ASSIGN_OR_RETURN(auto grid, ReadGridAxes(*file, vars.u_id));
  RETURN_IF_ERROR(CheckSameDims(*file, vars));
  if (vars.grid_relative) {
    return FailedPrecondition(file->name() + ": velocity '" + vars.u_name +
                              "' is grid-relative (x/y), which ReadForecast does not rotate: "
                              "use ReadCurvilinearForecast");
  }
  ForecastData data;
  data.path = file->name();
  data.u_variable = vars.u_name;
  data.v_variable = vars.v_name;
  data.lon_deg = grid.lon_deg.values;
  data.lat_deg = grid.lat_deg.values;
  data.depth_m = grid.depth_m.values;
  data.time_unix_s = grid.time_unix_s.values;
  if (!data.time_unix_s.empty()) {
    data.reference = ReadReferenceTime(*file, file->name(), data.time_unix_s.front());
  }
  RETURN_IF_ERROR(ReadComponent(*file, vars.u_id, grid, data.u_mps));
  RETURN_IF_ERROR(ReadComponent(*file, vars.v_id, grid, data.v_mps));
  if (Status s = CheckVelocityBound(file->name(), data.u_variable, data.u_mps, data.v_variable,
                                    data.v_mps);
      !s.ok()) {
    return s;
  }
  data.water_mask =
      MaskLandAtAnyTime(data.u_mps, data.v_mps, data.n_depth() * data.n_lat() * data.n_lon());
  const std::size_t n_dims = grid.dims.size();
  if (const auto floor_id =
          FindSeaFloorVariable(*file, grid.dims[n_dims - 2], grid.dims[n_dims - 1], false)) {
    ASSIGN_OR_RETURN(auto floor,
                     ReadSeaFloor(*file, *floor_id, grid.lat_deg.source, grid.lon_deg.source));
    data.floor_depth_m = std::move(floor);
  }
  return data;
}

}  // namespace

Result<ForecastData> ReadForecast(const std::string& path, const ReadOptions& options) {
  return ReadGuarded(options.source_name.empty() ? path : options.source_name,
                     [&] { return ReadOpened(NcFile::Open(path, options.source_name), options); });
}

Result<ForecastData> ReadForecastFromMemory(const std::string& name, std::string_view bytes,
                                            const ReadOptions& options) {
  return ReadGuarded(name, [&] { return ReadOpened(NcFile::OpenMemory(name, bytes), options); });
}

}  // namespace zermelo::core
