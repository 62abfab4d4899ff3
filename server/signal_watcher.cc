#include "server/signal_watcher.h"

#include <array>
#include <csignal>
#include <cstdlib>
#include <utility>

#include <pthread.h>
#include <spdlog/spdlog.h>

namespace zermelo::server {
namespace {

constexpr std::array<int, 5> kWatched = {SIGTERM, SIGINT, SIGHUP, SIGUSR1, SIGUSR2};

sigset_t WatchedSet() {
  sigset_t set;
  sigemptyset(&set);
  for (const int signal_number : kWatched) sigaddset(&set, signal_number);
  return set;
}

}  // namespace

void BlockServerSignals() {
  const sigset_t set = WatchedSet();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  struct sigaction ignore = {};
  ignore.sa_handler = SIG_IGN;  // NOLINT(cppcoreguidelines-pro-type-union-access): POSIX's union
  sigemptyset(&ignore.sa_mask);
  sigaction(SIGPIPE, &ignore, nullptr);
}

int ForcedExitCode(int signal_number) {
  return 128 + signal_number;
}

const char* SignalName(int signal_number) {
  switch (signal_number) {
    case SIGTERM:
      return "SIGTERM";
    case SIGINT:
      return "SIGINT";
    case SIGHUP:
      return "SIGHUP";
    case SIGUSR1:
      return "SIGUSR1";
    case SIGUSR2:
      return "SIGUSR2";
    default:
      return "signal";
  }
}

SignalWatcher::SignalWatcher(std::function<void()> on_hangup)
    : on_hangup_(std::move(on_hangup)), thread_([this] { Run(); }) {}

SignalWatcher::~SignalWatcher() {
  {
    const std::lock_guard lock(mutex_);
    exiting_ = true;
  }
  // Wakes the thread's sigwait; it sees exiting_ and returns without logging.
  pthread_kill(thread_.native_handle(), SIGUSR2);
  thread_.join();
}

int SignalWatcher::WaitForStop() {
  std::unique_lock lock(mutex_);
  stop_changed_.wait(lock, [this] { return stop_signal_ != 0; });
  return stop_signal_;
}

void SignalWatcher::Run() {
  const sigset_t set = WatchedSet();
  for (;;) {
    int signal_number = 0;
    if (sigwait(&set, &signal_number) != 0) continue;
    std::unique_lock lock(mutex_);
    if (exiting_) return;
    switch (signal_number) {
      case SIGTERM:
      case SIGINT:
        if (stop_signal_ == 0) {
          stop_signal_ = signal_number;
          stop_changed_.notify_all();
          break;
        }
        spdlog::critical(
            "{} while stopping after {}: exiting now (exit code {}) without waiting "
            "for running calls",
            SignalName(signal_number), SignalName(stop_signal_), ForcedExitCode(signal_number));
        spdlog::default_logger()->flush();
        std::_Exit(ForcedExitCode(signal_number));
      case SIGHUP:
        lock.unlock();  // on_hangup_ runs without the lock that WaitForStop takes
        on_hangup_();
        break;
      default:
        spdlog::info("{}: ignored (SIGTERM or SIGINT stops the server)", SignalName(signal_number));
        break;
    }
  }
}

}  // namespace zermelo::server
