// The server's signals, handled on one thread of their own with sigwait: an operator's stray
// SIGHUP or SIGUSR1 must not kill a server with calls running, and a second SIGTERM must end one
// whose drain hangs.
#pragma once

#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

namespace zermelo::server {

// Blocks SIGTERM, SIGINT, SIGHUP, SIGUSR1 and SIGUSR2 in the calling thread, and so in every
// thread started after it (they inherit the mask): only SignalWatcher's sigwait sees them.
// Ignores SIGPIPE (a write to a closed socket or pipe returns EPIPE instead). Call first in main.
void BlockServerSignals();

// Exit code of a process ended by a second stop signal: 128 + the signal, as a shell reports a
// process killed by it.
int ForcedExitCode(int signal_number);

// "SIGTERM" for SIGTERM; "signal N" for others.
const char* SignalName(int signal_number);

// Watches the signals BlockServerSignals blocked, on its own thread, and logs each:
// - SIGHUP calls `on_hangup` (on the watcher's thread) and the server keeps serving;
// - SIGUSR1, SIGUSR2 are ignored;
// - the first SIGTERM or SIGINT asks for a graceful stop (WaitForStop returns it);
// - a second one ends the process at once with ForcedExitCode, without waiting for the drain.
class SignalWatcher {
 public:
  explicit SignalWatcher(std::function<void()> on_hangup);
  ~SignalWatcher();  // stops the thread (a later stop signal then stays pending, unhandled)
  SignalWatcher(const SignalWatcher&) = delete;
  SignalWatcher& operator=(const SignalWatcher&) = delete;
  SignalWatcher(SignalWatcher&&) = delete;
  SignalWatcher& operator=(SignalWatcher&&) = delete;

  // Blocks until the first SIGTERM or SIGINT (also one that came before the call); its number.
  int WaitForStop();

 private:
  void Run();

  std::function<void()> on_hangup_;
  std::mutex mutex_;
  std::condition_variable stop_changed_;
  int stop_signal_ = 0;  // the first stop signal, 0 before it
  bool exiting_ = false;
  std::thread thread_;  // last: starts after the members it uses
};

}  // namespace zermelo::server
