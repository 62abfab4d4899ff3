#include "tests/support/child_process.h"

#include <csignal>
#include <fstream>
#include <sstream>
#include <thread>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;  // NOLINT(readability-redundant-declaration): POSIX declares it nowhere

namespace zermelo::test_support {
namespace {

constexpr std::chrono::milliseconds kPoll{20};

std::string ReadAll(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

ChildExit FromWaitStatus(int status) {
  ChildExit exit;
  if (WIFEXITED(status)) {
    exit.exited = true;
    exit.code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    exit.signal_number = WTERMSIG(status);
  }
  return exit;
}

}  // namespace

std::string ToString(const ChildExit& status) {
  return status.exited ? "exit " + std::to_string(status.code)
                       : "signal " + std::to_string(status.signal_number);
}

ChildProcess::ChildProcess(const std::vector<std::string>& argv, const std::filesystem::path& dir,
                           const std::string& name)
    : out_path_(dir / (name + ".out")), err_path_(dir / (name + ".err")) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out_path_.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err_path_.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  // The child starts with no signal blocked and default dispositions, whatever the test has.
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t none;
  sigemptyset(&none);
  sigset_t all;
  sigfillset(&all);
  posix_spawnattr_setsigmask(&attributes, &none);
  posix_spawnattr_setsigdefault(&attributes, &all);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  std::vector<char*> args;
  args.reserve(argv.size() + 1);
  for (const std::string& arg : argv) args.push_back(const_cast<char*>(arg.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  if (posix_spawn(&pid, args[0], &actions, &attributes, args.data(), environ) == 0) pid_ = pid;
  posix_spawnattr_destroy(&attributes);
  posix_spawn_file_actions_destroy(&actions);
}

ChildProcess::~ChildProcess() {
  if (Running()) {
    kill(pid_, SIGKILL);
    int status = 0;
    waitpid(pid_, &status, 0);
  }
}

bool ChildProcess::Signal(int signal_number) {
  return Running() && kill(pid_, signal_number) == 0;
}

bool ChildProcess::Running() {
  if (pid_ <= 0 || exit_) return false;
  int status = 0;
  if (waitpid(pid_, &status, WNOHANG) == pid_) {
    exit_ = FromWaitStatus(status);
    return false;
  }
  return true;
}

bool ChildProcess::WaitForText(const std::filesystem::path& file, std::string_view text,
                               std::chrono::seconds limit) {
  const auto give_up = std::chrono::steady_clock::now() + limit;
  while (true) {
    // Read after the running check: what a child wrote before it ended is not missed.
    const bool running = Running();
    if (ReadAll(file).find(text) != std::string::npos) return true;
    if (!running || std::chrono::steady_clock::now() > give_up) return false;
    std::this_thread::sleep_for(kPoll);
  }
}

bool ChildProcess::WaitForStdout(std::string_view text, std::chrono::seconds limit) {
  return WaitForText(out_path_, text, limit);
}

bool ChildProcess::WaitForStderr(std::string_view text, std::chrono::seconds limit) {
  return WaitForText(err_path_, text, limit);
}

std::optional<ChildExit> ChildProcess::WaitForExit(std::chrono::seconds limit) {
  const auto give_up = std::chrono::steady_clock::now() + limit;
  while (Running() && std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(kPoll);
  }
  return exit_;
}

std::string ChildProcess::Stdout() const {
  return ReadAll(out_path_);
}

std::string ChildProcess::Stderr() const {
  return ReadAll(err_path_);
}

ChildRun RunChild(const std::vector<std::string>& argv, const std::filesystem::path& dir,
                  const std::string& name) {
  ChildProcess child(argv, dir, name);
  ChildRun run;
  if (!child.started()) return run;
  run.exit = child.WaitForExit();
  run.out = child.Stdout();
  run.err = child.Stderr();
  return run;
}

int CountOccurrences(std::string_view text, std::string_view part) {
  if (part.empty()) return 0;
  int count = 0;
  for (std::size_t at = text.find(part); at != std::string_view::npos;
       at = text.find(part, at + part.size())) {
    ++count;
  }
  return count;
}

}  // namespace zermelo::test_support
