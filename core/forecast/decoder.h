// Decoder: turns a raw (packed) value of one netCDF variable into its physical value, or NaN for
// no data (_FillValue, or the type's default fill when there is none; missing_value, outside
// valid_min..valid_max, NaN). Internal to core/forecast; load time only.
#pragma once

#include <cmath>
#include <limits>
#include <optional>

#include <netcdf.h>

#include "core/forecast/nc_file.h"

namespace zermelo::core {

struct Decoder {
  double scale = 1.0;
  double offset = 0.0;
  std::optional<double> fill;
  std::optional<double> missing;
  std::optional<double> valid_min;
  std::optional<double> valid_max;

  double DecodeDouble(double raw) const {
    const bool no_data = std::isnan(raw) || (fill && raw == *fill) ||
                         (missing && raw == *missing) || (valid_min && raw < *valid_min) ||
                         (valid_max && raw > *valid_max);
    if (no_data) return std::numeric_limits<double>::quiet_NaN();
    return raw * scale + offset;
  }
  float Decode(double raw) const { return static_cast<float>(DecodeDouble(raw)); }
};

// netCDF's default fill value of a type: what values never written hold when a variable
// declares no _FillValue (NUG "Fill Values"). None for bytes, as the NUG advises readers, since
// every byte value is usually meaningful.
inline std::optional<double> DefaultFill(int type) {
  switch (type) {
    case NC_SHORT:
      return NC_FILL_SHORT;
    case NC_USHORT:
      return NC_FILL_USHORT;
    case NC_INT:
      return NC_FILL_INT;
    case NC_UINT:
      return NC_FILL_UINT;
    case NC_INT64:
      return static_cast<double>(NC_FILL_INT64);
    case NC_UINT64:
      return static_cast<double>(NC_FILL_UINT64);
    case NC_FLOAT:
      return NC_FILL_FLOAT;
    case NC_DOUBLE:
      return NC_FILL_DOUBLE;
    default:
      return std::nullopt;
  }
}

inline Decoder MakeDecoder(const NcFile& file, int varid) {
  const std::optional<double> fill = file.NumberAttribute(varid, "_FillValue");
  return {file.NumberAttribute(varid, "scale_factor").value_or(1.0),
          file.NumberAttribute(varid, "add_offset").value_or(0.0),
          fill ? fill : DefaultFill(file.VariableType(varid)),
          file.NumberAttribute(varid, "missing_value"),
          file.NumberAttribute(varid, "valid_min"),
          file.NumberAttribute(varid, "valid_max")};
}

}  // namespace zermelo::core
