// RateLimitedLog: decides when a repeated event gets a log line, so that a client retrying a bad
// request (a wrong token, in a loop) cannot flood the log, while the first one is logged at once
// and none goes uncounted.
#pragma once

#include <chrono>
#include <cstdint>
#include <mutex>
#include <optional>

namespace zermelo::server {

class RateLimitedLog {
 public:
  using Clock = std::chrono::steady_clock;

  explicit RateLimitedLog(Clock::duration interval) : interval_(interval) {}

  // Records one event at `now`. Returns how many events the line to log now stands for (this one
  // and those held back since the last line), or nothing when a line went out less than
  // `interval` ago. Thread-safe.
  std::optional<std::uint64_t> Record(Clock::time_point now) {
    const std::lock_guard lock(mutex_);
    ++held_;
    if (logged_once_ && now - last_ < interval_) return std::nullopt;
    logged_once_ = true;
    last_ = now;
    const std::uint64_t events = held_;
    held_ = 0;
    return events;
  }

 private:
  const Clock::duration interval_;
  std::mutex mutex_;
  bool logged_once_ = false;
  Clock::time_point last_;
  std::uint64_t held_ = 0;
};

}  // namespace zermelo::server
