#include "client/stream_retry.h"

#include "client/shown_text.h"

namespace zermelo::client {

grpc::Status CallStreamRetryingOnce(const std::string& call,
                                    const std::function<StreamAttempt()>& attempt,
                                    std::ostream& err) {
  const StreamAttempt first = attempt();
  if (first.status.error_code() != grpc::StatusCode::UNAVAILABLE) return first.status;
  if (first.got_message) {
    return {
        grpc::StatusCode::UNAVAILABLE,
        first.status.error_message() + " (not retried: the server had already started the work)"};
  }
  err << "zermelo: " << call << ": server unavailable (" << Shown(first.status.error_message())
      << "); retrying once, on the next server\n";
  const StreamAttempt second = attempt();
  if (second.status.error_code() != grpc::StatusCode::UNAVAILABLE) return second.status;
  return {grpc::StatusCode::UNAVAILABLE, second.status.error_message() + " (after one retry)"};
}

}  // namespace zermelo::client
