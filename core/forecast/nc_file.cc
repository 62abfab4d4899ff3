#include "core/forecast/nc_file.h"

#include <array>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <streambuf>
#include <system_error>
#include <utility>

#include <netcdf.h>
#include <netcdf_mem.h>

#include "core/common/safe_text.h"
#include "core/common/status_macros.h"
#include "core/forecast/classic_extent.h"
#include "core/forecast/hdf5_errors.h"
#include "core/forecast/metadata_probe.h"

namespace zermelo::core {
namespace {

// netCDF-C's own chunk cache for the files it opens (CHUNK_CACHE_SIZE, _NELEMS, _PREEMPTION).
constexpr std::size_t kChunkCacheBytes = std::size_t{16} << 20;
constexpr std::size_t kChunkCacheSlots = 4133;
constexpr float kChunkCachePreemption = 0.75F;

// Serialises every netCDF-C call in the process (netcdf-c#1373).
std::mutex& NetcdfMutex() {
  static std::mutex mutex;
  return mutex;
}

// Runs `call` (netCDF-C calls only, never another NcFile method) with the netCDF mutex held and
// HDF5's errors captured on this thread.
template <typename Call>
auto Locked(Call&& call) {
  const std::lock_guard lock(NetcdfMutex());
  CaptureHdf5Errors();
  return call();
}

// nc_strerror(rc), plus HDF5's innermost cause (netCDF-C says only "HDF error"), with the path
// replaced by `name`: HDF5 quotes file names in some of its messages.
std::string Describe(int rc, const std::string& hdf5_cause, const std::string& path,
                     const std::string& name) {
  std::string text = nc_strerror(rc);
  if (hdf5_cause.empty()) return text;
  std::string cause = hdf5_cause;
  for (std::size_t at = cause.find(path); !path.empty() && at != std::string::npos;
       at = cause.find(path, at + name.size())) {
    cause.replace(at, path.size(), name);
  }
  return text + " (HDF5: " + EscapeText(cause) + ")";
}

// "CDF" and a classic version byte (1, 2 or 5): CDF-1, CDF-2 (64-bit offset), CDF-5.
bool IsClassicMagic(std::string_view bytes) {
  return bytes.size() >= 4 && bytes.substr(0, 3) == "CDF" &&
         (bytes[3] == '\x01' || bytes[3] == '\x02' || bytes[3] == '\x05');
}

// An istream over bytes it does not copy: the classic header check reads the caller's buffer.
class ViewBuffer : public std::streambuf {
 public:
  explicit ViewBuffer(std::string_view bytes) {
    // Read only: the get area is char* by the standard's signature.
    char* begin = const_cast<char*>(bytes.data());
    setg(begin, begin, begin + bytes.size());
  }

 protected:
  pos_type seekoff(off_type offset, std::ios_base::seekdir direction,
                   std::ios_base::openmode /*which*/) override {
    off_type base = 0;
    if (direction == std::ios_base::cur) base = gptr() - eback();
    if (direction == std::ios_base::end) base = egptr() - eback();
    const off_type target = base + offset;
    if (target < 0 || target > egptr() - eback()) return {off_type{-1}};
    setg(eback(), eback() + target, egptr());
    return {target};
  }
  pos_type seekpos(pos_type position, std::ios_base::openmode which) override {
    return seekoff(static_cast<off_type>(position), std::ios_base::beg, which);
  }
};

bool StartsClassic(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  std::array<char, 4> magic{};
  return file.read(magic.data(), magic.size()) &&
         IsClassicMagic(std::string_view(magic.data(), magic.size()));
}

}  // namespace

Result<NcFile> NcFile::Open(const std::string& path, const std::string& name) {
  const std::string shown = name.empty() ? path : name;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    return NotFound(shown + ": forecast file not found");
  }
  if (std::filesystem::is_directory(path, ec)) {
    return InvalidArgument(shown + ": is a directory, not a netCDF file");
  }
  // Before netCDF-C sees it: it allocates what a classic header's counts ask for, and reads
  // past the end of a short classic file as zeros.
  if (StartsClassic(path)) {
    RETURN_IF_ERROR(CheckClassicFileSize(path, shown));
  } else {
    RETURN_IF_ERROR(ProbeFileMetadata(path, shown));
  }
  int ncid = -1;
  std::string hdf5_cause;
  const int rc = Locked([&] {
    const int result = nc_open(path.c_str(), NC_NOWRITE, &ncid);
    hdf5_cause = LastHdf5Error();
    return result;
  });
  if (rc != NC_NOERR) {
    return InvalidArgument(shown + ": cannot open as netCDF (not a netCDF file, truncated or " +
                           "unreadable): " + Describe(rc, hdf5_cause, path, shown));
  }
  return NcFile(ncid, path, shown);
}

Result<NcFile> NcFile::OpenMemory(const std::string& name, std::string_view bytes) {
  // The same checks as Open, before netCDF-C sees the bytes.
  if (IsClassicMagic(bytes)) {
    ViewBuffer view(bytes);
    std::istream in(&view);
    ASSIGN_OR_RETURN(const std::uint64_t end, ClassicDataEnd(in, name));
    if (end > bytes.size()) {
      return InvalidArgument(name + ": truncated: its header declares data up to byte " +
                             std::to_string(end) + " but it has " + std::to_string(bytes.size()) +
                             " bytes (" + std::to_string(end - bytes.size()) + " missing)");
    }
  }
  // No copy: nc_open_mem locks the caller's memory (NC_MEMIO_LOCKED: never freed or
  // reallocated) and, opened NC_NOWRITE, neither netCDF-C nor HDF5's core driver writes to it
  // (forecast_memory_test reads from a read-only mapping); the pointer is mutable only in the
  // signature.
  void* memory = const_cast<char*>(bytes.data());
  if (!IsClassicMagic(bytes)) {
    RETURN_IF_ERROR(ProbeMemoryMetadata(bytes, name));
  }
  int ncid = -1;
  std::string hdf5_cause;
  const int rc = Locked([&] {
    const int result = nc_open_mem(name.c_str(), NC_NOWRITE, bytes.size(), memory, &ncid);
    hdf5_cause = LastHdf5Error();
    return result;
  });
  if (rc != NC_NOERR) {
    return InvalidArgument(name + ": cannot open as netCDF (not a netCDF file, truncated or " +
                           "unreadable): " + Describe(rc, hdf5_cause, name, name));
  }
  // HDF5 gives a file image its default 1 MiB chunk cache, not the 16 MiB netCDF-C gives a file
  // it opens: a chunk bigger than that (the French coast file's are 1.2 MB) is inflated again
  // for every slab read, 9 times slower (zermelo-read-bench). The file's cache, per variable.
  Locked([&] {
    int format = 0;
    int n_vars = 0;
    if (nc_inq_format(ncid, &format) != NC_NOERR ||
        (format != NC_FORMAT_NETCDF4 && format != NC_FORMAT_NETCDF4_CLASSIC) ||
        nc_inq_nvars(ncid, &n_vars) != NC_NOERR) {
      return 0;
    }
    for (int varid = 0; varid < n_vars; ++varid) {
      nc_set_var_chunk_cache(ncid, varid, kChunkCacheBytes, kChunkCacheSlots,
                             kChunkCachePreemption);
    }
    return 0;
  });
  return NcFile(ncid, name, name);
}

NcFile::NcFile(NcFile&& other) noexcept
    : ncid_(std::exchange(other.ncid_, -1)),
      path_(std::move(other.path_)),
      name_(std::move(other.name_)) {}

NcFile& NcFile::operator=(NcFile&& other) noexcept {
  if (this != &other) {
    if (ncid_ >= 0) Locked([this] { return nc_close(ncid_); });
    ncid_ = std::exchange(other.ncid_, -1);
    path_ = std::move(other.path_);
    name_ = std::move(other.name_);
  }
  return *this;
}

NcFile::~NcFile() {
  if (ncid_ >= 0) Locked([this] { return nc_close(ncid_); });
}

Status NcFile::Check(int rc, std::string_view what, const std::string& hdf5_cause) const {
  if (rc == NC_NOERR) return OkStatus();
  return InvalidArgument(name_ + ": " + std::string(what) + ": " +
                         Describe(rc, hdf5_cause, path_, name_));
}

Status NcFile::Error(std::string_view reason) const {
  return InvalidArgument(name_ + ": " + std::string(reason));
}

int NcFile::NumVariables() const {
  int n = 0;
  if (Locked([&] { return nc_inq_nvars(ncid_, &n); }) != NC_NOERR) return 0;
  return n;
}

std::string NcFile::VariableName(int varid) const {
  std::array<char, NC_MAX_NAME + 1> name{};
  if (Locked([&] { return nc_inq_varname(ncid_, varid, name.data()); }) != NC_NOERR) return {};
  return name.data();
}

std::vector<int> NcFile::VariableDims(int varid) const {
  return Locked([&] {
    int ndims = 0;
    if (nc_inq_varndims(ncid_, varid, &ndims) != NC_NOERR || ndims <= 0) return std::vector<int>{};
    std::vector<int> dims(static_cast<std::size_t>(ndims));
    if (nc_inq_vardimid(ncid_, varid, dims.data()) != NC_NOERR) return std::vector<int>{};
    return dims;
  });
}

int NcFile::VariableType(int varid) const {
  nc_type type = NC_NAT;
  if (Locked([&] { return nc_inq_vartype(ncid_, varid, &type); }) != NC_NOERR) return NC_NAT;
  return type;
}

bool NcFile::IsNumeric(int varid) const {
  const int type = VariableType(varid);
  return type >= NC_BYTE && type <= NC_UINT64 && type != NC_CHAR;
}

std::string NcFile::DimName(int dimid) const {
  std::array<char, NC_MAX_NAME + 1> name{};
  if (Locked([&] { return nc_inq_dimname(ncid_, dimid, name.data()); }) != NC_NOERR) return {};
  return name.data();
}

std::size_t NcFile::DimLength(int dimid) const {
  std::size_t length = 0;
  if (Locked([&] { return nc_inq_dimlen(ncid_, dimid, &length); }) != NC_NOERR) return 0;
  return length;
}

std::optional<int> NcFile::FindVariable(const std::string& name) const {
  int varid = -1;
  if (Locked([&] { return nc_inq_varid(ncid_, name.c_str(), &varid); }) != NC_NOERR) {
    return std::nullopt;
  }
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
  return Locked([&]() -> std::optional<std::string> {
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
  });
}

std::optional<double> NcFile::NumberAttribute(int varid, const char* name) const {
  return Locked([&]() -> std::optional<double> {
    nc_type type = NC_NAT;
    std::size_t length = 0;
    if (nc_inq_att(ncid_, varid, name, &type, &length) != NC_NOERR || length == 0 ||
        type == NC_CHAR || type == NC_STRING) {
      return std::nullopt;
    }
    std::vector<double> values(length);
    if (nc_get_att_double(ncid_, varid, name, values.data()) != NC_NOERR) return std::nullopt;
    return values[0];
  });
}

Result<std::vector<double>> NcFile::ReadAxis(int varid) const {
  const std::vector<int> dims = VariableDims(varid);
  if (dims.size() != 1) return Error("variable '" + VariableName(varid) + "' is not 1-D");
  std::vector<double> values(DimLength(dims[0]));
  if (values.empty()) return Error("coordinate '" + VariableName(varid) + "' is empty");
  std::string cause;
  const int rc = Locked([&] {
    const int result = nc_get_var_double(ncid_, varid, values.data());
    cause = LastHdf5Error();
    return result;
  });
  RETURN_IF_ERROR(Check(rc, "reading '" + VariableName(varid) + "'", cause));
  const double scale = NumberAttribute(varid, "scale_factor").value_or(1.0);
  const double offset = NumberAttribute(varid, "add_offset").value_or(0.0);
  for (double& v : values) v = v * scale + offset;
  return values;
}

Status NcFile::ReadRaw(int varid, const std::vector<std::size_t>& start,
                       const std::vector<std::size_t>& count, double* out) const {
  std::string cause;
  const int rc = Locked([&] {
    const int result = nc_get_vara_double(ncid_, varid, start.data(), count.data(), out);
    cause = LastHdf5Error();
    return result;
  });
  return Check(rc, "reading '" + VariableName(varid) + "'", cause);
}

}  // namespace zermelo::core
