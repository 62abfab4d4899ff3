#include "core/forecast/sea_floor_variable.h"

#include <string>

#include "core/common/format.h"
#include "core/common/status_macros.h"
#include "core/forecast/decoder.h"

namespace zermelo::core {

std::optional<int> FindSeaFloorVariable(const NcFile& file, int y_dim, int x_dim, bool roms) {
  const std::vector<int> dims{y_dim, x_dim};
  std::optional<int> named_h;
  for (int varid = 0; varid < file.NumVariables(); ++varid) {
    if (!file.IsNumeric(varid) || file.VariableDims(varid) != dims) continue;
    if (file.TextAttribute(varid, "standard_name").value_or("") ==
        "sea_floor_depth_below_sea_level") {
      return varid;
    }
    if (roms && file.VariableName(varid) == "h") named_h = varid;
  }
  return named_h;
}

Status CheckSeaFloorDepths(const NcFile& file, const char* variable,
                           std::span<const double> depths) {
  for (const double depth : depths) {
    if (depth > kMaxSeaFloorM) {
      return file.Error("'" + std::string(variable) + "' (bathymetry) holds " +
                        FormatNumber(depth) + " m, deeper than " + FormatNumber(kMaxSeaFloorM) +
                        " m, which no ocean is");
    }
  }
  return OkStatus();
}

Result<std::vector<float>> ReadSeaFloor(const NcFile& file, int varid,
                                        std::span<const std::size_t> row_source,
                                        std::span<const std::size_t> col_source) {
  const std::vector<int> dims = file.VariableDims(varid);
  if (dims.size() != 2 || !file.IsNumeric(varid)) {
    return file.Error("'" + file.VariableName(varid) + "' (bathymetry) is not a numeric 2-D array");
  }
  const std::size_t n_rows = file.DimLength(dims[0]);
  const std::size_t n_cols = file.DimLength(dims[1]);
  std::vector<double> raw(n_rows * n_cols);
  RETURN_IF_ERROR(file.ReadRaw(varid, {0, 0}, {n_rows, n_cols}, raw.data()));
  const Decoder decoder = MakeDecoder(file, varid);
  for (double& value : raw) value = decoder.DecodeDouble(value);
  const std::string name = file.VariableName(varid);
  RETURN_IF_ERROR(CheckSeaFloorDepths(file, name.c_str(), raw));
  std::vector<float> out;
  out.reserve(row_source.size() * col_source.size());
  for (const std::size_t row : row_source) {
    for (const std::size_t col : col_source) {
      if (row >= n_rows || col >= n_cols) {
        return file.Error("'" + name + "' (bathymetry) is smaller than the forecast grid");
      }
      out.push_back(static_cast<float>(raw[row * n_cols + col]));
    }
  }
  return out;
}

}  // namespace zermelo::core
