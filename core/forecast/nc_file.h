// NcFile: a read-only netCDF-C file handle that turns return codes into Status.
//
// Internal to core/forecast. netCDF-C is not thread-safe (netcdf-c#1373): every NcFile call holds
// one process-wide mutex for its netCDF-C calls, so loads of different files may run on
// different threads (their netCDF-C calls take turns; decoding between them runs in parallel).
// One NcFile is still used from one thread at a time; never on request threads.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/common/status.h"

namespace zermelo::core {

class NcFile {
 public:
  // NOT_FOUND if `path` does not exist; INVALID_ARGUMENT if it is not a readable netCDF file or
  // is a classic-format file shorter than its header says (classic_extent.h).
  // Messages name the file `name` (empty: `path`), so that a server can keep its directories
  // out of what it tells clients.
  static Result<NcFile> Open(const std::string& path, const std::string& name = {});
  // The same over a netCDF file's bytes held in memory (nc_open_mem), read where they are, not
  // copied: `bytes` must outlive the NcFile. Named `name` in messages. INVALID_ARGUMENT if they
  // are not netCDF, or are a classic file shorter than its header says.
  static Result<NcFile> OpenMemory(const std::string& name, std::string_view bytes);

  NcFile(NcFile&& other) noexcept;
  NcFile& operator=(NcFile&& other) noexcept;
  NcFile(const NcFile&) = delete;
  NcFile& operator=(const NcFile&) = delete;
  ~NcFile();

  const std::string& path() const { return path_; }
  // How messages name the file.
  const std::string& name() const { return name_; }

  // INVALID_ARGUMENT "<name>: <reason>".
  Status Error(std::string_view reason) const;

  int NumVariables() const;
  std::string VariableName(int varid) const;
  // Dimension ids of a variable, slowest first.
  std::vector<int> VariableDims(int varid) const;
  // True for the numeric netCDF types (not char or string).
  bool IsNumeric(int varid) const;
  // The netCDF type (NC_FLOAT, ...), NC_NAT if unknown.
  int VariableType(int varid) const;
  std::string DimName(int dimid) const;
  std::size_t DimLength(int dimid) const;
  // The id of a variable by name, if it exists.
  std::optional<int> FindVariable(const std::string& name) const;
  // The 1-D coordinate variable of a dimension (same name, on that dimension only), if any.
  std::optional<int> CoordinateVariable(int dimid) const;

  // Text attribute (trailing NULs and blanks removed), if present and of type char.
  std::optional<std::string> TextAttribute(int varid, const char* name) const;
  // First value of a numeric attribute, converted to double, if present and numeric.
  std::optional<double> NumberAttribute(int varid, const char* name) const;

  // The whole of a 1-D variable as doubles, with scale_factor/add_offset applied.
  Result<std::vector<double>> ReadAxis(int varid) const;
  // The raw (still packed) values of a hyperslab, converted to double by netCDF-C.
  Status ReadRaw(int varid, const std::vector<std::size_t>& start,
                 const std::vector<std::size_t>& count, double* out) const;

 private:
  NcFile(int ncid, std::string path, std::string name)
      : ncid_(ncid), path_(std::move(path)), name_(std::move(name)) {}

  // OK if `rc` is NC_NOERR, else INVALID_ARGUMENT "<name>: <what>: <nc_strerror>" plus HDF5's
  // own cause (LastHdf5Error, taken under the same lock as the call), when it gave one.
  Status Check(int rc, std::string_view what, const std::string& hdf5_cause) const;

  int ncid_ = -1;
  std::string path_;
  std::string name_;
};

}  // namespace zermelo::core
