// How long a classic-format netCDF file (CDF-1, CDF-2 64-bit offset, CDF-5) must be for the data
// its header declares. netCDF-C reads past the end of a short classic file as zeros without an
// error, so a truncated file would load as still water; this is the check it does not make.
// (netCDF-4 files are HDF5, which refuses a truncated file itself.) Internal to core/forecast.
#pragma once

#include <cstdint>
#include <istream>
#include <string>

#include "core/common/status.h"

namespace zermelo::core {

// The offset one past the last data byte the header at the start of `in` declares: the largest
// begin + size of a fixed-size variable, and begin + (numrecs - 1) * recsize + size of a record
// variable (numrecs as the header says; a streaming header, whose numrecs netCDF-C derives from
// the file size, checks its fixed-size variables only). Padding after the last value is not
// required: some writers leave it out. INVALID_ARGUMENT naming `name` when the header is not a
// classic header or ends early.
Result<std::uint64_t> ClassicDataEnd(std::istream& in, const std::string& name);

// OK when the classic file at `path` is at least ClassicDataEnd bytes long; INVALID_ARGUMENT
// naming `name` with both sizes otherwise ("truncated: ... header declares ... bytes of data but
// the file has ...").
Status CheckClassicFileSize(const std::string& path, const std::string& name);

}  // namespace zermelo::core
