// Whether a forecast file stayed the same file with the same bytes while it was read. netCDF-C
// (classic files) and HDF5 (netCDF-4) read past a new end of file as zeros, and a file rewritten
// in place mixes two versions: a load that straddles such a change must not be served. Internal
// to core/forecast.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "core/common/status.h"

namespace zermelo::core {

// What stat(2) says identifies a file's version: device, inode, size and modification time
// (nanoseconds). A rename over the path changes the inode; a rewrite, the time and usually the
// size.
struct FileIdentity {
  std::uint64_t device = 0;
  std::uint64_t inode = 0;
  std::int64_t size = 0;
  std::int64_t modified_ns = 0;

  friend bool operator==(const FileIdentity&, const FileIdentity&) = default;
};

// The identity of the file at `path`, or nothing when stat fails (the reader then says why).
std::optional<FileIdentity> IdentifyFile(const std::string& path);

// Holds the file at `path` open (read only, non-blocking: a FIFO does not hang it) for as long as
// it lives, so that its inode cannot be freed and
// reused by a new file (which would look like the same file rewritten), and tells whether that
// file's size or modification time changed since it was opened.
class WatchedFile {
 public:
  explicit WatchedFile(const std::string& path);
  ~WatchedFile();
  WatchedFile(const WatchedFile&) = delete;
  WatchedFile& operator=(const WatchedFile&) = delete;

  bool is_open() const { return fd_ >= 0; }
  int fd() const { return fd_; }
  int open_errno() const { return open_errno_; }  // errno of a failed open or fstat, else 0
  const FileIdentity& opened() const { return opened_; }
  // OK when the file is as it was at open (or was never opened: the reader says why it could
  // not be); UNAVAILABLE naming `name` ("changed while it was read: try again") when its size
  // or modification time changed, since a retry after the writer is done succeeds. A rename
  // over the path or a removal changes nothing here: it leaves the file a reader had open
  // whole, so what it read is one version of the forecast.
  Status CheckUnchanged(const std::string& name) const;

 private:
  int fd_ = -1;
  int open_errno_ = 0;
  FileIdentity opened_;
};

}  // namespace zermelo::core
