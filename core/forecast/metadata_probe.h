// A bound on reading a netCDF-4 file's metadata: HDF5 can loop for ever on a damaged file.
//
// HDF5 1.10's global-heap reader (H5HG, behind variable-length attributes such as the
// DIMENSION_LIST netCDF-C reads for every variable) never advances past a free-space object of
// size 0, so a file with such a collection holds the thread in nc_inq_var, and with it the netCDF
// mutex and HDF5's own lock: every later load of any file waits. The probe opens the file in a
// forked child and walks what the readers ask for (every dimension, variable and attribute),
// under a CPU-time limit; only a file whose walk ends is opened in the process. The bound covers
// the metadata, not the reads of the data that follow. Internal to core/forecast.
#pragma once

#include <functional>
#include <mutex>
#include <string>

#include "core/common/status.h"

namespace zermelo::core {

// CPU seconds the child may use: a real forecast's metadata takes tens of milliseconds (`ncdump -h`
// of the real netCDF-4 files: 0.02 to 0.04 s), a looping file meets it whatever the machine's load.
inline constexpr int kMetadataProbeCpuSeconds = 2;
// Wall-clock guard for a child that stops without using CPU; generous, since a starved machine
// must not refuse a good file.
inline constexpr int kMetadataProbeWallSeconds = 600;

// Forks while holding `netcdf_mutex` (so that no other thread is inside netCDF-C or HDF5 at the
// fork), releases it in the parent, and waits. The child runs `open` (nc_open or nc_open_mem;
// returns a netCDF status and sets the id) and the walk, then exits. OK when the walk ended, or
// when the open or a call failed (the in-process open then reports why); INVALID_ARGUMENT
// naming `name` when the child met the CPU limit, crashed (a signal, or a sanitizer's exit) or
// outlived the guard: HDF5 crashes on some damaged files too, and the process is then the
// child.
Status ProbeMetadata(std::mutex& netcdf_mutex, const std::function<int(int* ncid)>& open,
                     const std::string& name);

}  // namespace zermelo::core
