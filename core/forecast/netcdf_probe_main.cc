// zermelo-netcdf-probe: walks a netCDF-4 file's metadata under a CPU-time limit, for
// core/forecast/metadata_probe.h, which starts it with posix_spawn and reads the verdict from
// the exit status (core/forecast/metadata_walk.h) and one line on stderr. A program of its own,
// not a forked copy of the server: fork() in a multi-threaded process allows only
// async-signal-safe calls, and HDF5 and the sanitizers' allocator are not.
//
//   zermelo-netcdf-probe --file PATH     opens PATH with nc_open
//   zermelo-netcdf-probe --memory NAME   opens the bytes on stdin (a memfd) with nc_open_mem
#include <cerrno>
#include <csignal>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include <hdf5.h>
#include <netcdf.h>
#include <netcdf_mem.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/forecast/chunk_index_check.h"
#include "core/forecast/hdf5_errors.h"
#include "core/forecast/metadata_probe.h"
#include "core/forecast/metadata_walk.h"

namespace {

using zermelo::core::kProbeOpenFailed;
using zermelo::core::kProbeUsage;

// One line on stderr, then the exit without atexit handlers: a sanitizer's leak check of
// HDF5's caches would turn a good file's walk into a failure.
[[noreturn]] void Finish(int code, std::string_view reason) {
  std::string line = "zermelo-netcdf-probe: ";
  line.append(reason);
  line.push_back('\n');
  // Nothing to do if the parent stopped listening.
  [[maybe_unused]] const ssize_t written = write(STDERR_FILENO, line.data(), line.size());
  _exit(code);
}

// The limits before HDF5 runs: no core file of a crash, SIGXCPU (its default action: the end)
// at the soft CPU limit and SIGKILL a second later.
void SetLimits() {
  const rlimit no_core{0, 0};
  setrlimit(RLIMIT_CORE, &no_core);
  for (const int crash : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGXCPU}) {
    std::signal(crash, SIG_DFL);  // NOLINT(cert-err33-c): the spawn already set the defaults
  }
  const rlimit cpu{zermelo::core::kMetadataProbeCpuSeconds,
                   zermelo::core::kMetadataProbeCpuSeconds + 1};
  if (setrlimit(RLIMIT_CPU, &cpu) != 0) {
    Finish(kProbeUsage, std::string("cannot set its CPU limit: ") +
                            std::strerror(errno));  // NOLINT(concurrency-mt-unsafe)
  }
}

// The file's bytes when they came on stdin (mapped, not copied), for the chunk index check.
struct Image {
  const void* bytes = nullptr;
  std::size_t size = 0;
};

// Opens the bytes on stdin: mapped (a memfd or a file), no copy.
int OpenStdin(const char* name, int* ncid, Image* image) {
  struct stat info {};
  if (fstat(STDIN_FILENO, &info) != 0 || !S_ISREG(info.st_mode)) {
    Finish(kProbeUsage, "--memory needs the bytes on stdin as a memfd or a file");
  }
  const auto size = static_cast<std::size_t>(info.st_size);
  if (size == 0) return nc_open_mem(name, NC_NOWRITE, 0, nullptr, ncid);
  void* bytes = mmap(nullptr, size, PROT_READ, MAP_PRIVATE, STDIN_FILENO, 0);
  if (bytes == MAP_FAILED) {
    Finish(kProbeUsage, std::string("cannot map stdin: ") +
                            std::strerror(errno));  // NOLINT(concurrency-mt-unsafe)
  }
  *image = {bytes, size};
  // Opened NC_NOWRITE, neither netCDF-C nor HDF5 writes to the memory (core/forecast/nc_file.cc).
  return nc_open_mem(name, NC_NOWRITE, size, bytes, ncid);
}

// The HDF5 file behind the walked netCDF-4 file: the path, or a copy of the image in memory.
hid_t OpenHdf5(const char* path, const Image& image) {
  if (image.bytes == nullptr) return H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t access = H5Pcreate(H5P_FILE_ACCESS);
  if (access < 0) return access;
  constexpr std::size_t kGrowBy = std::size_t{1} << 16U;  // unused: the image is opened read-only
  // HDF5 copies the image and never writes it: the cast only meets H5Pset_file_image's signature.
  void* bytes = const_cast<void*>(image.bytes);  // NOLINT(cppcoreguidelines-pro-type-const-cast)
  hid_t file = -1;
  if (H5Pset_fapl_core(access, kGrowBy, /*backing_store=*/false) >= 0 &&
      H5Pset_file_image(access, bytes, image.size) >= 0) {
    file = H5Fopen("image", H5F_ACC_RDONLY, access);
  }
  H5Pclose(access);
  return file;
}

std::uint64_t FileBytes(const char* path, const Image& image) {
  if (image.bytes != nullptr) return image.size;
  struct stat info {};
  return stat(path, &info) == 0 ? static_cast<std::uint64_t>(info.st_size) : 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) Finish(kProbeUsage, "usage: zermelo-netcdf-probe --file PATH | --memory NAME");
  const std::string_view mode = argv[1];
  if (mode != "--file" && mode != "--memory") {
    Finish(kProbeUsage, "unknown mode '" + std::string(mode) + "' (--file or --memory)");
  }
  SetLimits();
  zermelo::core::CaptureHdf5Errors();  // HDF5 prints nothing; the parent names the file
  int ncid = -1;
  Image image;
  const int rc =
      mode == "--file" ? nc_open(argv[2], NC_NOWRITE, &ncid) : OpenStdin(argv[2], &ncid, &image);
  if (rc != NC_NOERR) Finish(kProbeOpenFailed, std::string("open: ") + nc_strerror(rc));
  int format = 0;  // before the walk, which closes the file
  const bool hdf5 = nc_inq_format(ncid, &format) == NC_NOERR &&
                    (format == NC_FORMAT_NETCDF4 || format == NC_FORMAT_NETCDF4_CLASSIC);
  int nc_status = NC_NOERR;
  const int walked = zermelo::core::WalkMetadata(ncid, &nc_status);
  if (walked != zermelo::core::kProbeWalked) {
    Finish(walked, nc_status != NC_NOERR ? std::string(nc_strerror(nc_status))
                                         : std::string("an inquiry gave inconsistent counts"));
  }
  if (!hdf5) Finish(walked, "walked");  // classic formats have no chunk index
  const hid_t file = OpenHdf5(argv[2], image);
  if (file < 0) Finish(zermelo::core::kProbeCorrupt, "HDF5 cannot open it for the chunk check");
  const std::string chunks = zermelo::core::CheckChunkIndex(file, FileBytes(argv[2], image));
  if (!chunks.empty()) Finish(zermelo::core::kProbeCorrupt, chunks);
  Finish(walked, "walked");
}
