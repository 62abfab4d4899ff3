#include "core/forecast/file_identity.h"

#include <cerrno>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace zermelo::core {
namespace {

std::int64_t Nanoseconds(const timespec& time) {
  return static_cast<std::int64_t>(time.tv_sec) * 1000000000 + time.tv_nsec;
}

FileIdentity FromStat(const struct stat& info) {
  return FileIdentity{static_cast<std::uint64_t>(info.st_dev),
                      static_cast<std::uint64_t>(info.st_ino),
                      static_cast<std::int64_t>(info.st_size), Nanoseconds(info.st_mtim)};
}

std::optional<FileIdentity> Identify(int fd) {
  struct stat info {};
  if (fstat(fd, &info) != 0) return std::nullopt;
  return FromStat(info);
}

}  // namespace

std::optional<FileIdentity> IdentifyFile(const std::string& path) {
  struct stat info {};
  if (stat(path.c_str(), &info) != 0) return std::nullopt;
  return FromStat(info);
}

WatchedFile::WatchedFile(const std::string& path)
    : fd_(open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK)) {
  if (fd_ < 0) {
    open_errno_ = errno;
    return;
  }
  if (const auto identity = Identify(fd_)) {
    opened_ = *identity;
  } else {
    open_errno_ = errno;
    close(fd_);
    fd_ = -1;
  }
}

WatchedFile::~WatchedFile() {
  if (fd_ >= 0) close(fd_);
}

Status WatchedFile::CheckUnchanged(const std::string& name) const {
  if (fd_ < 0) return OkStatus();
  const std::optional<FileIdentity> now = Identify(fd_);
  if (now && now->size == opened_.size && now->modified_ns == opened_.modified_ns) {
    return OkStatus();
  }
  const std::string what = !now || now->size == opened_.size
                               ? std::string("was rewritten")
                               : "changed size (" + std::to_string(opened_.size) + " to " +
                                     std::to_string(now->size) + " bytes)";
  return {StatusCode::kUnavailable,
          name + ": the file " + what + " while it was read: try again when it is written"};
}

}  // namespace zermelo::core
