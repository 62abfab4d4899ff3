#include "core/forecast/metadata_probe.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstddef>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <netcdf.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/forecast/hdf5_errors.h"

#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(undefined_behavior_sanitizer)
#define ZERMELO_HAS_SANITIZER 1
#endif
#endif
#if !defined(ZERMELO_HAS_SANITIZER) && defined(__SANITIZE_ADDRESS__)
#define ZERMELO_HAS_SANITIZER 1
#endif
#ifndef ZERMELO_HAS_SANITIZER
#define ZERMELO_HAS_SANITIZER 0
#endif
#if ZERMELO_HAS_SANITIZER
#include <sanitizer/common_interface_defs.h>
#endif

namespace zermelo::core {
namespace {

int OpenDevNull() {
  return ::open("/dev/null", O_WRONLY | O_CLOEXEC);  // NOLINT(cppcoreguidelines-pro-type-vararg)
}

// Threads of this process: the entries of /proc/self/task.
std::size_t ThreadCount() {
  std::size_t count = 0;
  std::error_code error;
  for (auto it = std::filesystem::directory_iterator("/proc/self/task", error);
       !error && it != std::filesystem::directory_iterator(); it.increment(error)) {
    ++count;
  }
  return count;
}

// The child's exit codes; either failure is left to the in-process open to report. Any other
// exit (a sanitizer's report exits 1) is a crash.
constexpr int kWalked = 0;
constexpr int kOpenFailed = 10;
constexpr int kCallFailed = 11;

// Every inquiry the readers can make of the root group: dimensions, variables (netCDF-C reads a
// variable's dimension scales, HDF5's DIMENSION_LIST, at the first), their attributes and the
// global ones (an attribute's value is read with its variable's attributes).
int Walk(int ncid) {
  int n_dims = 0;
  int n_vars = 0;
  int n_global_atts = 0;
  int unlimited = -1;
  if (nc_inq(ncid, &n_dims, &n_vars, &n_global_atts, &unlimited) != NC_NOERR) return kCallFailed;
  // The root group's own dimensions are n_dims (nc_inq counts those of the group).
  std::vector<int> dim_ids(static_cast<std::size_t>(std::max(n_dims, 0)));
  int n_ids = 0;
  if (nc_inq_dimids(ncid, &n_ids, dim_ids.data(), 0) != NC_NOERR || n_ids != n_dims) {
    return kCallFailed;
  }
  std::array<char, NC_MAX_NAME + 1> name{};
  for (int d = 0; d < n_ids; ++d) {
    std::size_t length = 0;
    if (nc_inq_dim(ncid, dim_ids[static_cast<std::size_t>(d)], name.data(), &length) != NC_NOERR) {
      return kCallFailed;
    }
  }
  const auto walk_atts = [&](int varid, int n_atts) {
    for (int a = 0; a < n_atts; ++a) {
      nc_type type = NC_NAT;
      std::size_t length = 0;
      if (nc_inq_attname(ncid, varid, a, name.data()) != NC_NOERR ||
          nc_inq_att(ncid, varid, name.data(), &type, &length) != NC_NOERR) {
        return false;
      }
    }
    return true;
  };
  if (!walk_atts(NC_GLOBAL, n_global_atts)) return kCallFailed;
  std::array<int, NC_MAX_VAR_DIMS> var_dims{};
  for (int v = 0; v < n_vars; ++v) {
    nc_type type = NC_NAT;
    int n_var_dims = 0;
    int n_atts = 0;
    if (nc_inq_varndims(ncid, v, &n_var_dims) != NC_NOERR || n_var_dims > NC_MAX_VAR_DIMS ||
        nc_inq_var(ncid, v, name.data(), &type, &n_var_dims, var_dims.data(), &n_atts) !=
            NC_NOERR ||
        !walk_atts(v, n_atts)) {
      return kCallFailed;
    }
  }
  nc_close(ncid);
  return kWalked;
}

// In the forked child, which holds only this thread: limits, open, walk, _exit (no atexit
// handlers, no stdio flush, no sanitizer leak check of a copy of the parent).
[[noreturn]] void RunChild(const std::function<int(int* ncid)>& open) {
  const rlimit no_core{0, 0};
  setrlimit(RLIMIT_CORE, &no_core);
  // A crash in HDF5 ends the child by its signal, or by the sanitizer's exit, with no report of
  // its own: neither a fuzzer's crash handler (which would record the parent's input as a crash)
  // nor a sanitizer's report on the server's stderr. The parent names the file and the cause.
  for (const int crash : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) {
    std::signal(crash, SIG_DFL);  // NOLINT(cert-err33-c): nothing to do if it fails
  }
#if ZERMELO_HAS_SANITIZER
  __sanitizer_set_death_callback(nullptr);
#endif
  const int null_fd = OpenDevNull();
  if (null_fd >= 0) dup2(null_fd, STDERR_FILENO);
  // SIGXCPU at the soft limit (its default action, whatever the parent installed), SIGKILL a
  // second later.
  std::signal(SIGXCPU, SIG_DFL);  // NOLINT(cert-err33-c): nothing to do if it fails
  const rlimit cpu{kMetadataProbeCpuSeconds, kMetadataProbeCpuSeconds + 1};
  setrlimit(RLIMIT_CPU, &cpu);
  CaptureHdf5Errors();  // HDF5 prints nothing to the parent's stderr
  int ncid = -1;
  if (open(&ncid) != NC_NOERR) _exit(kOpenFailed);
  _exit(Walk(ncid));
}

}  // namespace

Status ProbeMetadata(std::mutex& netcdf_mutex, const std::function<int(int* ncid)>& open,
                     const std::string& name) {
  // The sanitizers' allocator is not fork-safe: a child forked while another thread holds its
  // lock waits for ever in malloc (seen: the server's faults_* tests under the asan preset, the
  // child in SizeClassAllocator64::GetFromAllocator). glibc's malloc is. So a sanitized process
  // with more than one thread opens the file without the probe; the fuzz targets keep it (one
  // fuzzing thread beside libFuzzer's RSS watcher, which sleeps).
#if defined(ZERMELO_FUZZING)
  constexpr bool kForkUnsafe = false;
#else
  constexpr bool kForkUnsafe = ZERMELO_HAS_SANITIZER == 1;
#endif
  if (kForkUnsafe && ThreadCount() > 1) return OkStatus();
  std::unique_lock lock(netcdf_mutex);
  const pid_t pid = fork();
  if (pid == 0) RunChild(open);
  const int fork_error = errno;
  lock.unlock();
  if (pid < 0) {
    return ResourceExhausted(name + ": cannot start the check of its netCDF-4 metadata: " +
                             std::strerror(fork_error));  // NOLINT(concurrency-mt-unsafe)
  }

  using Clock = std::chrono::steady_clock;
  const Clock::time_point guard = Clock::now() + std::chrono::seconds(kMetadataProbeWallSeconds);
  // Short naps first: a real file's walk ends within milliseconds.
  std::chrono::milliseconds nap(1);
  int status = 0;
  for (;;) {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (done < 0 && errno != EINTR) {
      return Internal(name + ": lost the check of its netCDF-4 metadata: " +
                      std::strerror(errno));  // NOLINT(concurrency-mt-unsafe)
    }
    if (Clock::now() > guard) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      return InvalidArgument(name +
                             ": reading its netCDF-4 (HDF5) metadata did not finish within " +
                             std::to_string(kMetadataProbeWallSeconds) + " s; not loaded");
    }
    std::this_thread::sleep_for(nap);
    nap = std::min(nap * 2, std::chrono::milliseconds(50));
  }
  if (WIFEXITED(status)) {
    const int code = WEXITSTATUS(status);
    if (code == kWalked || code == kOpenFailed || code == kCallFailed) return OkStatus();
    return InvalidArgument(name + ": HDF5 failed reading its netCDF-4 metadata (the check exited " +
                           std::to_string(code) + "); not loaded");
  }
  const int signal = WTERMSIG(status);
  if (signal == SIGXCPU || signal == SIGKILL) {
    return InvalidArgument(name + ": reading its netCDF-4 (HDF5) metadata did not finish within " +
                           std::to_string(kMetadataProbeCpuSeconds) +
                           " s of CPU (a damaged file: HDF5 loops on some); not loaded");
  }
  return InvalidArgument(name +
                         ": HDF5 failed reading its netCDF-4 metadata (the check died of signal " +
                         std::to_string(signal) + "); not loaded");
}

}  // namespace zermelo::core
