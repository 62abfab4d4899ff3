#include "core/forecast/bathymetry.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "core/common/format.h"
#include "core/common/status_macros.h"
#include "core/forecast/decoded_size.h"
#include "core/forecast/decoder.h"
#include "core/forecast/file_bytes.h"
#include "core/forecast/nc_file.h"
#include "core/forecast/read_guarded.h"
#include "core/forecast/sea_floor_variable.h"

namespace zermelo::core {
namespace {

// Rows read per netCDF call: a bounded staging buffer of doubles, not the whole grid twice.
constexpr std::size_t kStagingValues = std::size_t{1} << 20;

bool OneOf(const std::string& s, std::initializer_list<const char*> names) {
  return std::any_of(names.begin(), names.end(), [&](const char* n) { return s == n; });
}

// The 1-D coordinate for latitude (`want_lat`) or longitude: by standard_name, else by name.
std::optional<int> FindCoordinate(const NcFile& file, bool want_lat) {
  const char* standard = want_lat ? "latitude" : "longitude";
  std::optional<int> by_name;
  for (int varid = 0; varid < file.NumVariables(); ++varid) {
    if (file.VariableDims(varid).size() != 1 || !file.IsNumeric(varid)) continue;
    if (file.TextAttribute(varid, "standard_name").value_or("") == standard) return varid;
    const std::string name = file.VariableName(varid);
    if (!by_name &&
        (want_lat ? OneOf(name, {"lat", "latitude"}) : OneOf(name, {"lon", "longitude"}))) {
      by_name = varid;
    }
  }
  return by_name;
}

struct DepthVariable {
  int varid = -1;
  bool positive_up = true;
};

std::optional<DepthVariable> FindDepthVariable(const NcFile& file) {
  std::optional<DepthVariable> by_name;
  for (int varid = 0; varid < file.NumVariables(); ++varid) {
    const std::string sn = file.TextAttribute(varid, "standard_name").value_or("");
    if (sn == "sea_floor_depth_below_sea_level") return DepthVariable{varid, false};
    if (OneOf(sn,
              {"height_above_mean_sea_level", "altitude", "height_above_reference_ellipsoid"})) {
      return DepthVariable{varid, true};
    }
    if (!by_name && file.VariableName(varid) == "elevation") by_name = DepthVariable{varid, true};
  }
  return by_name;
}

Result<std::vector<double>> ReadCoordinate(const NcFile& file, int varid, bool lat) {
  const std::string name = file.VariableName(varid);
  RETURN_IF_ERROR(CheckAxisLengths(file, varid));
  ASSIGN_OR_RETURN(std::vector<double> values, file.ReadAxis(varid));
  const std::string where = "'" + name + "' (bathymetry " + (lat ? "latitude" : "longitude") + ")";
  if (values.size() < 2) return file.Error(where + " needs at least 2 points");
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (!std::isfinite(values[k])) {
      return file.Error(where + " holds a value that is not finite at index " + std::to_string(k));
    }
    if (k > 0 && !(values[k] > values[k - 1])) {
      return file.Error(where + " must be strictly increasing (" +
                        (lat ? "south to north" : "west to east") + "); it is not at index " +
                        std::to_string(k) + " (" + FormatNumber(values[k - 1]) + " then " +
                        FormatNumber(values[k]) + ")");
    }
  }
  const double limit = lat ? 90.0 : 360.0;
  if (values.front() < -limit || values.back() > limit) {
    return file.Error(where + " is outside -" + FormatNumber(limit) + ".." + FormatNumber(limit));
  }
  if (!lat && values.back() - values.front() > 360.0) {
    return file.Error(where + " spans more than 360 degrees");
  }
  return values;
}

Result<Bathymetry> ReadOpened(const Result<NcFile>& opened) {
  RETURN_IF_ERROR(opened);
  const NcFile& file = *opened;
  const std::optional<int> lat_id = FindCoordinate(file, true);
  const std::optional<int> lon_id = FindCoordinate(file, false);
  if (!lat_id || !lon_id) {
    return file.Error(
        "no 1-D latitude and longitude coordinates (lat/latitude, lon/longitude, or their CF "
        "standard_names) for a bathymetry");
  }
  const std::optional<DepthVariable> depth = FindDepthVariable(file);
  if (!depth) {
    return file.Error(
        "no bathymetry variable: 'elevation' (or standard_name height_above_mean_sea_level), "
        "positive up, or standard_name sea_floor_depth_below_sea_level, positive down");
  }
  Bathymetry out;
  out.path = file.name();
  out.variable = file.VariableName(depth->varid);
  out.positive_up = depth->positive_up;
  const std::string where = "'" + out.variable + "' (bathymetry)";
  const std::vector<int> dims = file.VariableDims(depth->varid);
  const int lat_dim = file.VariableDims(*lat_id).front();
  const int lon_dim = file.VariableDims(*lon_id).front();
  if (!file.IsNumeric(depth->varid) || dims.size() != 2 || dims[0] != lat_dim ||
      dims[1] != lon_dim) {
    return file.Error(where + " must be a numeric 2-D array on (" + file.VariableName(*lat_id) +
                      ", " + file.VariableName(*lon_id) + ")");
  }
  const std::size_t n_lat = file.DimLength(lat_dim);
  const std::size_t n_lon = file.DimLength(lon_dim);
  if (n_lat != 0 && n_lon > kMaxBathymetryCells / n_lat) {
    return ResourceExhausted(file.name() + ": " + where + " holds " + std::to_string(n_lat) +
                             " x " + std::to_string(n_lon) + " values, above the limit of " +
                             std::to_string(kMaxBathymetryCells) +
                             ": cut it to the missions' region first");
  }
  ASSIGN_OR_RETURN(out.lat_deg, ReadCoordinate(file, *lat_id, true));
  ASSIGN_OR_RETURN(out.lon_deg, ReadCoordinate(file, *lon_id, false));

  const Decoder decoder = MakeDecoder(file, depth->varid);
  const double sign = depth->positive_up ? -1.0 : 1.0;
  out.depth_m.resize(n_lat * n_lon);
  const std::size_t rows_per_read = std::max<std::size_t>(1, kStagingValues / n_lon);
  std::vector<double> staging(std::min(n_lat, rows_per_read) * n_lon);
  for (std::size_t row0 = 0; row0 < n_lat; row0 += rows_per_read) {
    const std::size_t rows = std::min(rows_per_read, n_lat - row0);
    RETURN_IF_ERROR(file.ReadRaw(depth->varid, {row0, 0}, {rows, n_lon}, staging.data()));
    for (std::size_t k = 0; k < rows * n_lon; ++k) {
      const std::size_t row = row0 + k / n_lon;
      const std::size_t col = k % n_lon;
      const double raw = staging[k];
      const double value = decoder.DecodeDouble(raw);
      const bool fill = !std::isnan(raw) && std::isnan(value);
      const auto at = [&] {
        return " at lat " + FormatNumber(out.lat_deg[row]) + ", lon " +
               FormatNumber(out.lon_deg[col]);
      };
      if (fill) {
        out.depth_m[row * n_lon + col] = std::numeric_limits<float>::quiet_NaN();
        continue;
      }
      if (!std::isfinite(value)) {
        return file.Error(where + " holds " + FormatNumber(raw) + at() +
                          ", not a depth (mark no data with _FillValue)");
      }
      const double depth_m = sign * value;
      if (std::abs(depth_m) > kMaxSeaFloorM) {
        return file.Error(where + " holds " + FormatNumber(value) + " m" + at() + ", beyond +-" +
                          FormatNumber(kMaxSeaFloorM) +
                          " m, which no sea floor or land is (is it in metres?)");
      }
      out.depth_m[row * n_lon + col] = static_cast<float>(depth_m);
    }
  }
  return out;
}

}  // namespace

std::string Bathymetry::Extent() const {
  return "lon " + FormatNumber(lon_deg.front()) + ".." + FormatNumber(lon_deg.back()) + ", lat " +
         FormatNumber(lat_deg.front()) + ".." + FormatNumber(lat_deg.back());
}

Result<Bathymetry> LoadBathymetry(const std::string& path, const std::string& name,
                                  std::size_t max_bytes) {
  const std::string& shown = name.empty() ? path : name;
  return ReadGuarded(shown, [&]() -> Result<Bathymetry> {
    // Parsed from one checked copy of the bytes, as forecasts are (load_forecast.h).
    ASSIGN_OR_RETURN(FileBytes bytes, ReadFileBytes(path, shown, max_bytes));
    return ReadOpened(NcFile::OpenMemory(shown, bytes.view()));
  });
}

Result<Bathymetry> LoadBathymetryFromMemory(const std::string& name, std::string_view bytes) {
  return ReadGuarded(name, [&] { return ReadOpened(NcFile::OpenMemory(name, bytes)); });
}

}  // namespace zermelo::core
