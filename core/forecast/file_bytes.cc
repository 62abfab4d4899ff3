#include "core/forecast/file_bytes.h"

#include <cerrno>
#include <chrono>
#include <system_error>
#include <thread>

#include <sys/stat.h>
#include <unistd.h>

#include "core/common/status_macros.h"
#include "core/forecast/file_identity.h"

namespace zermelo::core {
namespace {

using Nanoseconds = std::chrono::nanoseconds;

constexpr std::chrono::seconds kClockSkew{10};  // a modification time this far ahead: not a tick

// How long after a file's modification time its bytes are taken as settled: a read that starts
// later than one tick of the kernel's coarse clock after that time (4 ms at HZ 250, 10 ms at the
// lowest HZ, 100) would see any later write change the time. Filesystems with whole-second
// times (FAT keeps 2 s) round down to their resolution.
Nanoseconds SettlingTime(std::int64_t modified_ns) {
  if (modified_ns % 1000000000 == 0) return std::chrono::seconds(2);
  return std::chrono::milliseconds(15);
}

std::int64_t NowNs() {
  return std::chrono::duration_cast<Nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// strerror's text, thread-safely.
std::string SystemError(int error) {
  return std::error_code(error, std::generic_category()).message();
}

Status OpenError(const std::string& name, int error) {
  if (error == ENOENT || error == ENOTDIR) return NotFound(name + ": forecast file not found");
  return InvalidArgument(name + ": cannot be read: " + SystemError(error));
}

Status Changed(const std::string& name, std::size_t expected, std::size_t got) {
  return {StatusCode::kUnavailable, name + ": the file changed size while it was read (" +
                                        std::to_string(expected) + " bytes at open, " +
                                        std::to_string(got) +
                                        " readable): try again when it is written"};
}

// What the open file is, before anything is allocated for it.
Status CheckReadable(const WatchedFile& watched, const std::string& name, std::size_t max_bytes) {
  struct stat info {};
  if (fstat(watched.fd(), &info) != 0) return OpenError(name, errno);
  if (S_ISDIR(info.st_mode)) return InvalidArgument(name + ": is a directory, not a netCDF file");
  if (!S_ISREG(info.st_mode)) return InvalidArgument(name + ": is not a regular file");
  const auto size = static_cast<std::size_t>(watched.opened().size);
  if (max_bytes > 0 && size > max_bytes) {
    return ResourceExhausted(name + ": the file has " + std::to_string(size) +
                             " bytes, more than the " + std::to_string(max_bytes) +
                             " bytes a forecast may hold here (it is read whole into memory "
                             "before it is parsed)");
  }
  return OkStatus();
}

// The whole open file into `bytes` (its size at open), checked unchanged after.
Status ReadWhole(const WatchedFile& watched, const std::string& name, FileBytes& bytes) {
  const std::size_t size = bytes.size();
  std::size_t done = 0;
  while (done < size) {
    const ssize_t got =
        pread(watched.fd(), bytes.data() + done, size - done, static_cast<off_t>(done));
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) return InvalidArgument(name + ": cannot be read: " + SystemError(errno));
    if (got == 0) return Changed(name, size, done);  // it shrank
    done += static_cast<std::size_t>(got);
  }
  return watched.CheckUnchanged(name);
}

}  // namespace

FileBytes::FileBytes(std::size_t size)
    : data_(std::make_unique_for_overwrite<char[]>(size)),  // NOLINT(modernize-avoid-c-arrays)
      size_(size) {}

Result<FileBytes> ReadFileBytes(const std::string& path, const std::string& name,
                                std::size_t max_bytes, const std::function<void()>& before_read) {
  const WatchedFile watched(path);
  if (!watched.is_open()) return OpenError(name, watched.open_errno());
  RETURN_IF_ERROR(CheckReadable(watched, name, max_bytes));
  FileBytes bytes(static_cast<std::size_t>(watched.opened().size));
  bytes.set_identity(watched.opened());
  for (int read = 1;; ++read) {
    const std::int64_t started_ns = NowNs();
    if (before_read) before_read();
    RETURN_IF_ERROR(ReadWhole(watched, name, bytes));
    // A write after the open but within the tick of the last one would not change the time: a
    // read counts only when that tick lies a settling time before the read began. Otherwise the
    // same open file is read again once it has settled (a file renamed over the path since is
    // not this one; a write to this one after the tick changes its time). A time far in the
    // future is a clock out of step, e.g. over NFS: nothing to wait for.
    const std::int64_t modified_ns = watched.opened().modified_ns;
    const Nanoseconds settle = SettlingTime(modified_ns);
    const Nanoseconds age(started_ns - modified_ns);
    if (age >= settle || age < -kClockSkew || read == 2) return bytes;
    std::this_thread::sleep_for(settle - age);
  }
}

}  // namespace zermelo::core
