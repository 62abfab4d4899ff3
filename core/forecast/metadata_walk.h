// The walk of a netCDF-4 file's metadata that zermelo-netcdf-probe runs under its CPU limit
// (core/forecast/metadata_probe.h says why), and the exit codes by which the probe reports it.
// Internal to core/forecast: only the probe program calls Walk.
#pragma once

namespace zermelo::core {

// The probe program's exit codes. A failed open is left to the in-process open to report (bytes
// that are not netCDF fail there the same way, before HDF5 reads any metadata). A failed inquiry
// refuses the file: after HDF5 has failed on a piece of metadata, asking for it again in the
// process can crash (a fuzz finding: a variable's failed dimension-scale read, repeated by the
// reader's attribute lookup, sent H5HG_read into a memcpy of garbage length). Any other exit (a
// sanitizer's report exits 1) or a signal is a crash.
inline constexpr int kProbeWalked = 0;
inline constexpr int kProbeUsage = 2;  // bad arguments or unreadable input: a reason on stderr
inline constexpr int kProbeOpenFailed = 10;
inline constexpr int kProbeCallFailed = 11;
// The walk ended but the chunk index is damaged (core/forecast/chunk_index_check.h): refused,
// with the reason on stderr.
inline constexpr int kProbeCorrupt = 12;

// Every inquiry the readers can make of the root group of the open file `ncid`: dimensions,
// variables (netCDF-C reads a variable's dimension scales, HDF5's DIMENSION_LIST, at the first),
// their attributes and the global ones. Closes the file when the walk ends; returns
// kProbeWalked, or kProbeCallFailed with the failed call's netCDF status in *nc_status.
int WalkMetadata(int ncid, int* nc_status);

}  // namespace zermelo::core
