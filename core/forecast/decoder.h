// Decoder: turns a raw (packed) value of one netCDF variable into its physical value, or NaN for
// no data (_FillValue, missing_value, outside valid_min..valid_max, NaN). Internal to
// core/forecast; load time only.
#pragma once

#include <cmath>
#include <limits>
#include <optional>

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

inline Decoder MakeDecoder(const NcFile& file, int varid) {
  return {file.NumberAttribute(varid, "scale_factor").value_or(1.0),
          file.NumberAttribute(varid, "add_offset").value_or(0.0),
          file.NumberAttribute(varid, "_FillValue"),
          file.NumberAttribute(varid, "missing_value"),
          file.NumberAttribute(varid, "valid_min"),
          file.NumberAttribute(varid, "valid_max")};
}

}  // namespace zermelo::core
