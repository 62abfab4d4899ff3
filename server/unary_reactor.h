// UnaryReactor: a unary call finished from a worker thread, logged with the status the client saw.
//
// The worker calls Complete() exactly once. OnCancel (client cancelled, deadline passed, server
// shutting down) requests the stop a job may poll. OnDone reports the call's status as the client
// saw it: when gRPC cancelled the call, the server's own status never reached the client, so the
// log says CANCELLED or DEADLINE_EXCEEDED rather than what the worker returned. Every error goes
// out with its details (server/error_details.h), its field looked up in the call's request.
#pragma once

#include <chrono>
#include <functional>
#include <stop_token>
#include <utility>

#include <grpcpp/grpcpp.h>

#include "server/error_details.h"
#include "server/status_mapping.h"

namespace zermelo::server {

class UnaryReactor : public grpc::ServerUnaryReactor {
 public:
  // `on_done` runs once when the call is over, with the status the client saw.
  using DoneCallback = std::function<void(const grpc::Status&)>;
  // `context` and `request` must be the call's: gRPC keeps them alive until OnDone returns.
  UnaryReactor(grpc::CallbackServerContext* context, const google::protobuf::Message* request,
               DoneCallback on_done)
      : context_(context), request_(request), on_done_(std::move(on_done)) {}

  std::stop_token stop_token() const { return stop_.get_token(); }

  // Sends `status`; the caller must not touch the reactor afterwards.
  void Complete(grpc::Status status) {
    status_ = WithErrorDetails(LimitStatus(std::move(status)), request_);
    Finish(status_);
  }

  void OnCancel() override { stop_.request_stop(); }

  void OnDone() override {
    on_done_(SeenStatus(status_, context_->IsCancelled(),
                        std::chrono::system_clock::now() >= context_->deadline()));
    delete this;
  }

 private:
  grpc::CallbackServerContext* context_;
  const google::protobuf::Message* request_;
  DoneCallback on_done_;
  std::stop_source stop_;
  grpc::Status status_;  // written before Finish, read in OnDone (which Finish precedes)
};

}  // namespace zermelo::server
