// A real program run by a test (zermelo-server, zermelo): started with posix_spawn, its stdout
// and stderr sent to files, signalled and waited for. Every wait has a limit, a guard against a
// hang, never a verdict: a test that needs one state polls until it is there.
#pragma once

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <sys/types.h>

namespace zermelo::test_support {

// How a child ended: exit(code) or killed by a signal.
struct ChildExit {
  bool exited = false;  // exit(code); else killed by `signal_number`
  int code = -1;
  int signal_number = 0;
};

// "exit 3", "signal 9".
std::string ToString(const ChildExit& status);

// Generous limit for anything a test waits on (a sanitizer build on a loaded machine is slow).
inline constexpr std::chrono::seconds kHangGuard{120};

class ChildProcess {
 public:
  // Starts argv[0] (a path) with argv; stdout and stderr go to `dir`/`name`.out and .err.
  ChildProcess(const std::vector<std::string>& argv, const std::filesystem::path& dir,
               const std::string& name);
  ~ChildProcess();  // kills (SIGKILL) and reaps the child if it still runs
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ChildProcess(ChildProcess&&) = delete;
  ChildProcess& operator=(ChildProcess&&) = delete;

  bool started() const { return pid_ > 0; }
  // Sends `signal_number`; false when the child has already ended.
  bool Signal(int signal_number);
  // True while the child runs (reaps it when it has ended).
  bool Running();
  // Waits until stdout (or stderr) holds `text`, or the child ends, or the limit; true if found.
  bool WaitForStdout(std::string_view text, std::chrono::seconds limit = kHangGuard);
  bool WaitForStderr(std::string_view text, std::chrono::seconds limit = kHangGuard);
  // Waits for the child to end; nullopt at the limit (the child is then left running).
  std::optional<ChildExit> WaitForExit(std::chrono::seconds limit = kHangGuard);

  std::string Stdout() const;
  std::string Stderr() const;

 private:
  bool WaitForText(const std::filesystem::path& file, std::string_view text,
                   std::chrono::seconds limit);

  std::filesystem::path out_path_;
  std::filesystem::path err_path_;
  pid_t pid_ = -1;
  std::optional<ChildExit> exit_;
};

// Runs argv to its end (within the hang guard); the exit and both outputs.
struct ChildRun {
  std::optional<ChildExit> exit;
  std::string out;
  std::string err;
};
ChildRun RunChild(const std::vector<std::string>& argv, const std::filesystem::path& dir,
                  const std::string& name);

// How many times `part` occurs in `text` (non-overlapping).
int CountOccurrences(std::string_view text, std::string_view part);

}  // namespace zermelo::test_support
