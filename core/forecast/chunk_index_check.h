// The check of a netCDF-4 file's chunk index that zermelo-netcdf-probe makes after its metadata
// walk (core/forecast/metadata_probe.h). HDF5 allocates a chunk's stored size, as the chunk index
// gives it, before it reads the chunk: a damaged index that claims a 4 GiB chunk in a 24 KB file
// made the reader's first read of that variable allocate 4 GiB (a fuzz finding, netcdf_forecast).
// netCDF-C does not show the index, so the check opens the file with HDF5 itself. Internal to
// core/forecast: only the probe program calls it.
#pragma once

#include <cstdint>
#include <string>

#include <hdf5.h>

namespace zermelo::core {

// The largest chunk a dataset may declare (its dimensions times its type's size). The real
// forecasts' chunks are kilobytes to a few megabytes; HDF5's own limit is 4 GiB.
inline constexpr std::uint64_t kMaxChunkBytes = std::uint64_t{256} << 20U;

// Every dataset of the root group of the open HDF5 file `file`, of `file_bytes` bytes: a chunked
// one's chunks may declare at most kMaxChunkBytes, and all its chunks together may claim at most
// the file's size (they are stored in it). Empty when every dataset passes, else the reason
// naming the variable ("variable 'time': its chunks claim 4294967295 bytes, more than the
// file's 23917"), or naming the HDF5 call that failed.
std::string CheckChunkIndex(hid_t file, std::uint64_t file_bytes);

}  // namespace zermelo::core
