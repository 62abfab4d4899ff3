// StopCondition: what a long computation polls to know it must stop (OMPL's ptc).
//
// It combines a cancellation token with a steady-clock deadline. No deadline is
// time_point::max(); the condition never does arithmetic on it. Cheap to copy; thread-safe.
#pragma once

#include <chrono>
#include <stop_token>

namespace zermelo::core {

class StopCondition {
 public:
  using Clock = std::chrono::steady_clock;

  StopCondition() = default;  // never stops
  explicit StopCondition(std::stop_token token,
                         Clock::time_point deadline = Clock::time_point::max())
      : token_(std::move(token)), deadline_(deadline) {}
  static StopCondition WithDeadline(Clock::time_point deadline) {
    return StopCondition(std::stop_token(), deadline);
  }

  bool ShouldStop() const { return token_.stop_requested() || Clock::now() >= deadline_; }
  // Why it stopped, for the outcome: cancellation wins over the deadline.
  bool Cancelled() const { return token_.stop_requested(); }

 private:
  std::stop_token token_;
  Clock::time_point deadline_ = Clock::time_point::max();
};

}  // namespace zermelo::core
