// NcFile: a read-only netCDF-C file handle that turns return codes into Status.
//
// Internal to core/forecast. netCDF-C is not thread-safe (netcdf-c#1373): use an NcFile only
// while loading, from one thread, and never on request threads.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/status.h"

namespace zermelo::core {

class NcFile {
 public:
  // NOT_FOUND if `path` does not exist; INVALID_ARGUMENT if it is not a readable netCDF file.
  static Result<NcFile> Open(const std::string& path);
  // The same over a netCDF file's bytes held in memory (nc_open_mem; the NcFile keeps its own
  // copy), named `name` in messages as a path would be. INVALID_ARGUMENT if they are not netCDF.
  static Result<NcFile> OpenMemory(const std::string& name, std::string_view bytes);

  NcFile(NcFile&& other) noexcept;
  NcFile& operator=(NcFile&& other) noexcept;
  NcFile(const NcFile&) = delete;
  NcFile& operator=(const NcFile&) = delete;
  ~NcFile();

  const std::string& path() const { return path_; }

  // OK if `rc` is NC_NOERR, else INVALID_ARGUMENT "<path>: <what>: <nc_strerror>".
  Status Check(int rc, std::string_view what) const;
  // INVALID_ARGUMENT "<path>: <reason>".
  Status Error(std::string_view reason) const;

  int NumVariables() const;
  std::string VariableName(int varid) const;
  // Dimension ids of a variable, slowest first.
  std::vector<int> VariableDims(int varid) const;
  // True for the numeric netCDF types (not char or string).
  bool IsNumeric(int varid) const;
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
  NcFile(int ncid, std::string path, std::vector<char> memory = {})
      : ncid_(ncid), path_(std::move(path)), memory_(std::move(memory)) {}

  int ncid_ = -1;
  std::string path_;
  std::vector<char> memory_;  // OpenMemory's bytes: netCDF-C reads them until nc_close
};

}  // namespace zermelo::core
