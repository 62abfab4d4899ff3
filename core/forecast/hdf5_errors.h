// HDF5's error reports for netCDF-4 files, kept for our own Status messages instead of printed.
//
// Debian's HDF5 is built thread-safe, which makes its automatic error printing a per-thread
// setting: netCDF-C turns it off only on the thread that first initialises the library, so an
// HDF5 failure on any other thread (a server worker) printed "HDF5-DIAG: Error detected ..." to
// stderr, outside the log format. Internal to core/forecast; call with the netCDF mutex held
// (NcFile does).
#pragma once

#include <string>

namespace zermelo::core {

// Replaces HDF5's printing on the calling thread with a handler that keeps the innermost error
// description, and clears what was kept. Cheap after the first call on a thread.
void CaptureHdf5Errors();

// The innermost description of the last HDF5 error on this thread since CaptureHdf5Errors
// (e.g. "truncated file: eof = 1000, sblock->base_addr = 0, stored_eof = 2345"), empty if none.
std::string LastHdf5Error();

}  // namespace zermelo::core
