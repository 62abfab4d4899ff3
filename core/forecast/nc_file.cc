#include "core/forecast/nc_file.h"

#include <array>
#include <filesystem>
#include <system_error>
#include <utility>

#include <netcdf.h>
#include <netcdf_mem.h>

namespace zermelo::core {

Result<NcFile> NcFile::Open(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    return NotFound(path + ": forecast file not found");
  }
  if (std::filesystem::is_directory(path, ec)) {
    return InvalidArgument(path + ": is a directory, not a netCDF file");
  }
  int ncid = -1;
  const int rc = nc_open(path.c_str(), NC_NOWRITE, &ncid);
  if (rc != NC_NOERR) {
    return InvalidArgument(path + ": cannot open as netCDF (not a netCDF file, truncated or " +
                           "unreadable): " + nc_strerror(rc));
  }
  return NcFile(ncid, path);
}

Result<NcFile> NcFile::OpenMemory(const std::string& name, std::string_view bytes) {
  // A copy: nc_open_mem takes a mutable buffer, and netCDF-C reads it until nc_close (a moved
  // vector keeps its buffer).
  std::vector<char> memory(bytes.begin(), bytes.end());
  int ncid = -1;
  const int rc = nc_open_mem(name.c_str(), NC_NOWRITE, memory.size(), memory.data(), &ncid);
  if (rc != NC_NOERR) {
    return InvalidArgument(name + ": cannot open as netCDF (not a netCDF file, truncated or " +
                           "unreadable): " + nc_strerror(rc));
  }
  return NcFile(ncid, name, std::move(memory));
}

NcFile::NcFile(NcFile&& other) noexcept
    : ncid_(std::exchange(other.ncid_, -1)),
      path_(std::move(other.path_)),
      memory_(std::move(other.memory_)) {}

NcFile& NcFile::operator=(NcFile&& other) noexcept {
  if (this != &other) {
    if (ncid_ >= 0) nc_close(ncid_);
    ncid_ = std::exchange(other.ncid_, -1);
    path_ = std::move(other.path_);
    memory_ = std::move(other.memory_);
  }
  return *this;
}

NcFile::~NcFile() {
  if (ncid_ >= 0) nc_close(ncid_);
}

Status NcFile::Check(int rc, std::string_view what) const {
  if (rc == NC_NOERR) return OkStatus();
  return InvalidArgument(path_ + ": " + std::string(what) + ": " + nc_strerror(rc));
}

Status NcFile::Error(std::string_view reason) const {
  return InvalidArgument(path_ + ": " + std::string(reason));
}

int NcFile::NumVariables() const {
  int n = 0;
  if (nc_inq_nvars(ncid_, &n) != NC_NOERR) return 0;
  return n;
}

std::string NcFile::VariableName(int varid) const {
  std::array<char, NC_MAX_NAME + 1> name{};
  if (nc_inq_varname(ncid_, varid, name.data()) != NC_NOERR) return {};
  return name.data();
}

std::vector<int> NcFile::VariableDims(int varid) const {
  int ndims = 0;
  if (nc_inq_varndims(ncid_, varid, &ndims) != NC_NOERR || ndims <= 0) return {};
  std::vector<int> dims(static_cast<std::size_t>(ndims));
  if (nc_inq_vardimid(ncid_, varid, dims.data()) != NC_NOERR) return {};
  return dims;
}

bool NcFile::IsNumeric(int varid) const {
  nc_type type = NC_NAT;
  if (nc_inq_vartype(ncid_, varid, &type) != NC_NOERR) return false;
  return type >= NC_BYTE && type <= NC_UINT64 && type != NC_CHAR;
}

std::string NcFile::DimName(int dimid) const {
  std::array<char, NC_MAX_NAME + 1> name{};
  if (nc_inq_dimname(ncid_, dimid, name.data()) != NC_NOERR) return {};
  return name.data();
}

std::size_t NcFile::DimLength(int dimid) const {
  std::size_t length = 0;
  if (nc_inq_dimlen(ncid_, dimid, &length) != NC_NOERR) return 0;
  return length;
}

std::optional<int> NcFile::FindVariable(const std::string& name) const {
  int varid = -1;
  if (nc_inq_varid(ncid_, name.c_str(), &varid) != NC_NOERR) return std::nullopt;
  return varid;
}

std::optional<int> NcFile::CoordinateVariable(int dimid) const {
  const auto varid = FindVariable(DimName(dimid));
  if (!varid) return std::nullopt;
  const std::vector<int> dims = VariableDims(*varid);
  if (dims.size() != 1 || dims[0] != dimid || !IsNumeric(*varid)) return std::nullopt;
  return varid;
}

std::optional<std::string> NcFile::TextAttribute(int varid, const char* name) const {
  nc_type type = NC_NAT;
  std::size_t length = 0;
  if (nc_inq_att(ncid_, varid, name, &type, &length) != NC_NOERR || type != NC_CHAR) {
    return std::nullopt;
  }
  std::string text(length, '\0');
  if (length > 0 && nc_get_att_text(ncid_, varid, name, text.data()) != NC_NOERR) {
    return std::nullopt;
  }
  while (!text.empty() && (text.back() == '\0' || text.back() == ' ')) text.pop_back();
  return text;
}

std::optional<double> NcFile::NumberAttribute(int varid, const char* name) const {
  nc_type type = NC_NAT;
  std::size_t length = 0;
  if (nc_inq_att(ncid_, varid, name, &type, &length) != NC_NOERR || length == 0 ||
      type == NC_CHAR || type == NC_STRING) {
    return std::nullopt;
  }
  std::vector<double> values(length);
  if (nc_get_att_double(ncid_, varid, name, values.data()) != NC_NOERR) return std::nullopt;
  return values[0];
}

Result<std::vector<double>> NcFile::ReadAxis(int varid) const {
  const std::vector<int> dims = VariableDims(varid);
  if (dims.size() != 1) return Error("variable '" + VariableName(varid) + "' is not 1-D");
  std::vector<double> values(DimLength(dims[0]));
  if (values.empty()) return Error("coordinate '" + VariableName(varid) + "' is empty");
  if (Status s = Check(nc_get_var_double(ncid_, varid, values.data()),
                       "reading '" + VariableName(varid) + "'");
      !s.ok()) {
    return s;
  }
  const double scale = NumberAttribute(varid, "scale_factor").value_or(1.0);
  const double offset = NumberAttribute(varid, "add_offset").value_or(0.0);
  for (double& v : values) v = v * scale + offset;
  return values;
}

Status NcFile::ReadRaw(int varid, const std::vector<std::size_t>& start,
                       const std::vector<std::size_t>& count, double* out) const {
  return Check(nc_get_vara_double(ncid_, varid, start.data(), count.data(), out),
               "reading '" + VariableName(varid) + "'");
}

}  // namespace zermelo::core
