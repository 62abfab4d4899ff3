// StreamReactor: a server-streaming call whose events come from a worker thread.
//
// gRPC allows one write in flight per stream, so events queue here and go out one after another
// from OnWriteDone. Progress events are droppable: a newer one replaces an unsent older one, so a
// slow client never makes a search wait or the queue grow, and at most one goes out per
// kProgressInterval (none for a call that finishes sooner: a small plan costs one write). The
// worker ends the call with Complete() exactly once; the reactor finishes after the last queued
// event is written and deletes itself in OnDone. OnCancel (client cancelled, deadline passed, or
// the server shutting down past its grace period) requests the stop that the worker's search polls.
// The call is logged with the status the client saw: after a cancellation, not the worker's.
// Every error goes out with its details (server/error_details.h), its field looked up in the
// call's request.
#pragma once

#include <chrono>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <stop_token>
#include <utility>

#include <grpcpp/grpcpp.h>

#include "server/error_details.h"
#include "server/status_mapping.h"

namespace zermelo::server {

template <typename Event>
class StreamReactor : public grpc::ServerWriteReactor<Event> {
 public:
  // `on_done` runs once when the call is over (for the per-RPC log line), with the status the
  // client saw. `context` and `request` must be the call's: gRPC keeps them alive until OnDone
  // returns.
  using DoneCallback = std::function<void(const grpc::Status&)>;
  StreamReactor(grpc::CallbackServerContext* context, const google::protobuf::Message* request,
                DoneCallback on_done)
      : context_(context), request_(request), on_done_(std::move(on_done)) {}

  std::stop_token stop_token() const { return stop_.get_token(); }

  static constexpr std::chrono::milliseconds kProgressInterval{100};

  // Thread-safe. `droppable` events (progress) may be replaced by a later droppable one, and are
  // dropped when one was sent less than kProgressInterval ago.
  void Post(Event event, bool droppable) {
    std::unique_lock lock(mutex_);
    if (broken_ || finishing_) return;
    if (droppable) {
      const auto now = std::chrono::steady_clock::now();
      if (now - last_progress_ < kProgressInterval) return;
      last_progress_ = now;
    }
    if (droppable && !pending_.empty() && pending_.back().second) {
      pending_.back().first = std::move(event);
      return;
    }
    pending_.emplace_back(std::move(event), droppable);
    if (!writing_) StartNextLocked(lock);
  }

  // The worker's last call: after it the worker must not touch the reactor.
  void Complete(grpc::Status status) {
    std::unique_lock lock(mutex_);
    finishing_ = true;
    status_ = WithErrorDetails(LimitStatus(std::move(status)), request_);
    if (!writing_) FinishLocked(lock);
  }

  void OnWriteDone(bool ok) override {
    std::unique_lock lock(mutex_);
    writing_ = false;
    if (!ok) {
      // The client is gone: nothing more can be sent; stop the work.
      broken_ = true;
      pending_.clear();
      stop_.request_stop();
    }
    if (!pending_.empty()) {
      StartNextLocked(lock);
    } else if (finishing_) {
      FinishLocked(lock);
    }
  }

  void OnCancel() override { stop_.request_stop(); }

  void OnDone() override {
    on_done_(SeenStatus(status_, context_->IsCancelled(),
                        std::chrono::system_clock::now() >= context_->deadline()));
    delete this;
  }

 private:
  // Takes the front event and writes it, outside the lock.
  void StartNextLocked(std::unique_lock<std::mutex>& lock) {
    current_ = std::move(pending_.front().first);
    pending_.pop_front();
    writing_ = true;
    lock.unlock();
    this->StartWrite(&current_);
  }
  // Finish may run OnDone (which deletes this) on another thread at once: release the lock first.
  void FinishLocked(std::unique_lock<std::mutex>& lock) {
    if (finished_) return;
    finished_ = true;
    const grpc::Status status = status_;
    lock.unlock();
    this->Finish(status);
  }

  grpc::CallbackServerContext* context_;
  const google::protobuf::Message* request_;
  DoneCallback on_done_;
  std::stop_source stop_;
  std::mutex mutex_;
  std::deque<std::pair<Event, bool>> pending_;
  Event current_;  // the event being written: untouched until OnWriteDone
  bool writing_ = false;
  bool finishing_ = false;
  bool finished_ = false;
  bool broken_ = false;
  grpc::Status status_;
  std::chrono::steady_clock::time_point last_progress_ = std::chrono::steady_clock::now();
};

}  // namespace zermelo::server
