// A bound on reading a netCDF-4 file's metadata: HDF5 can loop for ever on a damaged file.
//
// HDF5 1.10's global-heap reader (H5HG, behind variable-length attributes such as the
// DIMENSION_LIST netCDF-C reads for every variable) never advances past a free-space object of
// size 0, so a file with such a collection holds the thread in nc_inq_var, and with it the netCDF
// mutex and HDF5's own lock: every later load of any file waits. The probe runs a program of its
// own, zermelo-netcdf-probe (core/forecast/netcdf_probe_main.cc), started with posix_spawn: it
// opens the file and walks what the readers ask for (every dimension, variable and attribute,
// core/forecast/metadata_walk.h) under a CPU-time limit it sets itself; only a file whose walk
// ends is opened in the process. A separate program, not a fork: fork() in a multi-threaded
// process allows only async-signal-safe calls (the sanitizers' allocator deadlocked in such a
// child). The bound covers the metadata, not the reads of the data that follow. Internal to
// core/forecast, except MetadataProbeProgram, which the server checks at start.
#pragma once

#include <string>
#include <string_view>

#include "core/common/status.h"

namespace zermelo::core {

// CPU seconds the probe may use: a real forecast's metadata takes tens of milliseconds
// (`ncdump -h` of the real netCDF-4 files: 0.02 to 0.04 s), a looping file meets it whatever the
// machine's load.
inline constexpr int kMetadataProbeCpuSeconds = 2;
// Wall-clock guard for a probe that stops without using CPU; generous, since a starved machine
// must not refuse a good file.
inline constexpr int kMetadataProbeWallSeconds = 600;

// The program's file name, looked for in the folder of the running executable
// (/proc/self/exe), and the environment variable that names another path instead (tests).
inline constexpr const char* kMetadataProbeProgramName = "zermelo-netcdf-probe";
inline constexpr const char* kMetadataProbeEnvironment = "ZERMELO_NETCDF_PROBE";

// The probe program's path: $ZERMELO_NETCDF_PROBE when set and not empty, else
// zermelo-netcdf-probe beside the running executable. INTERNAL naming the path when it is not
// an executable file (an incomplete installation: nothing a client can mend).
Result<std::string> MetadataProbeProgram();

// Probes the file at `path` (opened with nc_open) or `bytes` (nc_open_mem; passed to the
// program through a sealed memfd, never a file in a shared folder). OK when the walk ended, or
// when the open or an inquiry failed (the in-process open then reports why); INVALID_ARGUMENT
// naming `name` when the program met the CPU limit, crashed (a signal, or a sanitizer's exit) or
// outlived the wall-clock guard (it is then killed): HDF5 crashes on some damaged files too;
// INTERNAL when the program is missing or cannot be started.
Status ProbeFileMetadata(const std::string& path, const std::string& name);
Status ProbeMemoryMetadata(std::string_view bytes, const std::string& name);

}  // namespace zermelo::core
