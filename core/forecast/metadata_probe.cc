#include "core/forecast/metadata_probe.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/common/safe_text.h"
#include "core/forecast/metadata_walk.h"

extern char** environ;  // NOLINT(readability-redundant-declaration): POSIX declares it nowhere

namespace zermelo::core {
namespace {

std::string ErrnoText(int error) {
  return std::strerror(error);  // NOLINT(concurrency-mt-unsafe): glibc's is thread-safe
}

// A file descriptor closed at the end of its scope.
class Fd {
 public:
  explicit Fd(int fd = -1) : fd_(fd) {}
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  Fd(Fd&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}
  Fd& operator=(Fd&& other) noexcept {
    std::swap(fd_, other.fd_);
    return *this;
  }
  ~Fd() { Reset(); }
  [[nodiscard]] int get() const { return fd_; }
  void Reset() {
    if (fd_ >= 0) close(fd_);
    fd_ = -1;
  }

 private:
  int fd_;
};

// The program's spawn settings: an empty signal mask and every signal at its default action
// (the server blocks its signals in every thread, and a blocked SIGXCPU would not end a loop
// before the hard limit's SIGKILL).
class SpawnAttributes {
 public:
  SpawnAttributes() {
    posix_spawnattr_init(&attr_);
    sigset_t none;
    sigemptyset(&none);
    sigset_t all;
    sigfillset(&all);
    posix_spawnattr_setsigmask(&attr_, &none);
    posix_spawnattr_setsigdefault(&attr_, &all);
    posix_spawnattr_setflags(&attr_, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  }
  SpawnAttributes(const SpawnAttributes&) = delete;
  SpawnAttributes& operator=(const SpawnAttributes&) = delete;
  ~SpawnAttributes() { posix_spawnattr_destroy(&attr_); }
  [[nodiscard]] const posix_spawnattr_t* get() const { return &attr_; }

 private:
  posix_spawnattr_t attr_{};
};

// stdin from `input` (or /dev/null), stdout to /dev/null, stderr to `report`.
class SpawnFiles {
 public:
  SpawnFiles(int input, int report) {
    posix_spawn_file_actions_init(&actions_);
    if (input >= 0) {
      posix_spawn_file_actions_adddup2(&actions_, input, STDIN_FILENO);
    } else {
      posix_spawn_file_actions_addopen(&actions_, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    }
    posix_spawn_file_actions_addopen(&actions_, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_adddup2(&actions_, report, STDERR_FILENO);
  }
  SpawnFiles(const SpawnFiles&) = delete;
  SpawnFiles& operator=(const SpawnFiles&) = delete;
  ~SpawnFiles() { posix_spawn_file_actions_destroy(&actions_); }
  [[nodiscard]] const posix_spawn_file_actions_t* get() const { return &actions_; }

 private:
  posix_spawn_file_actions_t actions_{};
};

// The start of what the program wrote on stderr (its one line, or a sanitizer's report), read
// as it comes so that a long report never fills the pipe and stalls the program.
class ReportReader {
 public:
  explicit ReportReader(Fd pipe) : pipe_(std::move(pipe)) {}

  // Waits up to `nap` for output and reads what there is; sleeps instead once the pipe is shut.
  void Read(std::chrono::milliseconds nap) {
    if (pipe_.get() < 0) {
      std::this_thread::sleep_for(nap);
      return;
    }
    pollfd ready{pipe_.get(), POLLIN, 0};
    if (poll(&ready, 1, static_cast<int>(nap.count())) <= 0) return;
    std::array<char, 4096> chunk{};
    const ssize_t got = read(pipe_.get(), chunk.data(), chunk.size());
    if (got == 0 || (got < 0 && errno != EINTR && errno != EAGAIN)) {
      pipe_.Reset();
      return;
    }
    if (got > 0 && text_.size() < kKept) {
      text_.append(chunk.data(), std::min(static_cast<std::size_t>(got), kKept - text_.size()));
    }
  }

  // The program's own line, without its name, or empty (a crash writes none).
  [[nodiscard]] std::string Line() const {
    const std::string prefix = std::string(kMetadataProbeProgramName) + ": ";
    const std::size_t at = text_.find(prefix);
    if (at == std::string::npos) return {};
    const std::size_t begin = at + prefix.size();
    return EscapeText(text_.substr(begin, text_.find('\n', begin) - begin));
  }

 private:
  static constexpr std::size_t kKept = 4096;
  Fd pipe_;
  std::string text_;
};

std::string NotFinished(const std::string& name, const std::string& within) {
  return name + ": reading its netCDF-4 (HDF5) metadata did not finish within " + within +
         "; not loaded";
}

// Runs the program with `mode` and `argument`, stdin from `input`, and reads its verdict.
Status RunProbe(const char* mode, const std::string& argument, int input, const std::string& name) {
  Result<std::string> program = MetadataProbeProgram();
  if (!program.ok()) return program.status();
  std::array<int, 2> ends{-1, -1};
  if (pipe2(ends.data(), O_CLOEXEC) != 0) {
    return ResourceExhausted(
        name + ": cannot start the check of its netCDF-4 metadata: " + ErrnoText(errno));
  }
  Fd read_end(ends[0]);
  Fd write_end(ends[1]);
  fcntl(read_end.get(), F_SETFL, O_NONBLOCK);  // NOLINT(cppcoreguidelines-pro-type-vararg)

  std::string program_arg = *program;
  std::string mode_arg = mode;
  std::string value_arg = argument;
  std::array<char*, 4> argv{program_arg.data(), mode_arg.data(), value_arg.data(), nullptr};
  const SpawnFiles files(input, write_end.get());
  const SpawnAttributes attributes;
  pid_t pid = -1;
  const int spawn_error =
      posix_spawn(&pid, program->c_str(), files.get(), attributes.get(), argv.data(), environ);
  write_end.Reset();  // the program holds the only writing end: its exit ends the pipe
  if (spawn_error != 0) {
    return Internal(name + ": cannot start " + *program + " (the check of its netCDF-4 " +
                    "metadata): " + ErrnoText(spawn_error));
  }

  ReportReader report(std::move(read_end));
  using Clock = std::chrono::steady_clock;
  const Clock::time_point guard = Clock::now() + std::chrono::seconds(kMetadataProbeWallSeconds);
  // Short naps first: a real file's walk ends within milliseconds.
  std::chrono::milliseconds nap(1);
  int status = 0;
  for (;;) {
    report.Read(nap);
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (done < 0 && errno != EINTR) {
      return Internal(name + ": lost the check of its netCDF-4 metadata: " + ErrnoText(errno));
    }
    if (Clock::now() > guard) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      return InvalidArgument(NotFinished(name, std::to_string(kMetadataProbeWallSeconds) + " s"));
    }
    nap = std::min(nap * 2, std::chrono::milliseconds(50));
  }
  for (int i = 0; i < 4; ++i) report.Read(std::chrono::milliseconds(0));  // the last line
  if (WIFEXITED(status)) {
    const int code = WEXITSTATUS(status);
    if (code == kProbeWalked || code == kProbeOpenFailed) return OkStatus();
    if (code == kProbeCorrupt) return InvalidArgument(name + ": " + report.Line() + "; not loaded");
    if (code == kProbeCallFailed) {  // not asked again in the process: metadata_walk.h says why
      return InvalidArgument(name + ": netCDF-C cannot read its netCDF-4 metadata (" +
                             report.Line() + "); not loaded");
    }
    if (code == kProbeUsage) {
      return Internal(name + ": the check of its netCDF-4 metadata failed: " + report.Line());
    }
    return InvalidArgument(name + ": HDF5 failed reading its netCDF-4 metadata (the check exited " +
                           std::to_string(code) + "); not loaded");
  }
  const int signal = WTERMSIG(status);
  if (signal == SIGXCPU || signal == SIGKILL) {
    return InvalidArgument(NotFinished(name, std::to_string(kMetadataProbeCpuSeconds) +
                                                 " s of CPU (a damaged file: HDF5 loops on some)"));
  }
  return InvalidArgument(name +
                         ": HDF5 failed reading its netCDF-4 metadata (the check died of signal " +
                         std::to_string(signal) + "); not loaded");
}

}  // namespace

Result<std::string> MetadataProbeProgram() {
  std::filesystem::path program;
  // Read at each use: a test may name another program.
  const char* chosen = std::getenv(kMetadataProbeEnvironment);  // NOLINT(concurrency-mt-unsafe)
  if (chosen != nullptr && *chosen != '\0') {
    program = chosen;
  } else {
    std::error_code error;
    const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
    if (error) {
      return Internal(std::string("cannot find ") + kMetadataProbeProgramName +
                      ": /proc/self/exe: " + error.message());
    }
    program = self.parent_path() / kMetadataProbeProgramName;
  }
  std::error_code error;
  const bool regular = std::filesystem::is_regular_file(program, error);
  const int access_error = regular && access(program.c_str(), X_OK) != 0 ? errno : 0;
  if (!regular || access_error != 0) {
    const std::string why =
        !regular ? (error ? error.message() : "not a regular file") : ErrnoText(access_error);
    return Internal(std::string("the netCDF-4 metadata check program ") + program.string() +
                    " cannot be run (" + why + "): install " + kMetadataProbeProgramName +
                    " beside this program, or name it with " + kMetadataProbeEnvironment);
  }
  return program.string();
}

Status ProbeFileMetadata(const std::string& path, const std::string& name) {
  return RunProbe("--file", path, -1, name);
}

Status ProbeMemoryMetadata(std::string_view bytes, const std::string& name) {
  Fd memory(memfd_create("zermelo-netcdf-probe", MFD_CLOEXEC | MFD_ALLOW_SEALING));
  if (memory.get() < 0) {
    return ResourceExhausted(name + ": cannot pass its bytes to the check of its netCDF-4 " +
                             "metadata (memfd_create): " + ErrnoText(errno));
  }
  for (std::size_t done = 0; done < bytes.size();) {
    const ssize_t wrote = write(memory.get(), bytes.data() + done, bytes.size() - done);
    if (wrote < 0 && errno == EINTR) continue;
    if (wrote <= 0) {
      return ResourceExhausted(name + ": cannot pass its bytes to the check of its netCDF-4 " +
                               "metadata (memfd): " + ErrnoText(errno));
    }
    done += static_cast<std::size_t>(wrote);
  }
  // The program sees exactly these bytes: no one can change them any more.
  // NOLINTNEXTLINE(cppcoreguidelines-pro-type-vararg)
  fcntl(memory.get(), F_ADD_SEALS, F_SEAL_SHRINK | F_SEAL_GROW | F_SEAL_WRITE | F_SEAL_SEAL);
  return RunProbe("--memory", name, memory.get(), name);
}

}  // namespace zermelo::core
