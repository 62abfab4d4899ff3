// A forecast file's bytes, read once into memory and checked to be one version of the file.
//
// netCDF-C and HDF5 do not survive a file's bytes changing under them: a file truncated or
// rewritten in place while they read it crashed the server (SIGSEGV, SIGABRT) or read as zeros.
// A private copy cannot change, so LoadForecast parses one (nc_open_mem) and the parsers never
// touch the file. Internal to core/forecast.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include "core/common/status.h"
#include "core/forecast/file_identity.h"

namespace zermelo::core {

// Bytes as read: not zero-initialised first, so a large file is not written twice.
class FileBytes {
 public:
  FileBytes() = default;
  explicit FileBytes(std::size_t size);

  std::string_view view() const { return {data_.get(), size_}; }
  char* data() { return data_.get(); }
  std::size_t size() const { return size_; }
  // The version of the file the bytes are (its stat at open, unchanged through the read).
  const FileIdentity& identity() const { return identity_; }
  void set_identity(const FileIdentity& identity) { identity_ = identity; }

 private:
  std::unique_ptr<char[]> data_;  // NOLINT(modernize-avoid-c-arrays): uninitialised, sized once
  std::size_t size_ = 0;
  FileIdentity identity_;
};

// The whole of the file at `path`, named `name` in messages. The open file's size and
// modification time (fstat) must be the same before and after the read. A file modified less
// than a settling time before the read (15 ms, over a tick of the kernel's file clock; 2 s on a
// filesystem with whole-second times) is read again through the same open file once that time
// has passed, since a second change within one tick would leave its time unchanged; a file
// renamed over the path meanwhile does not matter (the open file is one whole version). Errors:
// NOT_FOUND (no such file), INVALID_ARGUMENT (a directory, not a regular file, unreadable),
// RESOURCE_EXHAUSTED (more than max_bytes, from its size before anything is allocated; 0: no
// bound), UNAVAILABLE ("changed while it was read": a retry after the writer is done succeeds).
// `before_read` (tests) runs before each read of the bytes.
Result<FileBytes> ReadFileBytes(const std::string& path, const std::string& name,
                                std::size_t max_bytes,
                                const std::function<void()>& before_read = {});

}  // namespace zermelo::core
