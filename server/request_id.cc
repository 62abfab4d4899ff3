#include "server/request_id.h"

#include <array>
#include <cstdint>
#include <random>

namespace zermelo::server {

std::string RequestIdProblem(std::string_view id) {
  if (id.empty()) return "empty";
  if (id.size() > kMaxRequestIdBytes) {
    return "longer than " + std::to_string(kMaxRequestIdBytes) + " bytes (got " +
           std::to_string(id.size()) + ")";
  }
  for (const char c : id) {
    if (c < 0x20 || c > 0x7E) return "holds a byte that is not printable ASCII";
  }
  return {};
}

std::string NewRequestId() {
  // One engine per thread, seeded from the OS: ids must not repeat across threads or restarts.
  thread_local std::mt19937_64 engine = [] {
    std::random_device device;
    std::seed_seq seed{device(), device(), device(), device(), device(), device()};
    return std::mt19937_64(seed);
  }();
  static constexpr std::string_view kHex = "0123456789abcdef";
  std::string id;
  id.reserve(32);
  for (int word = 0; word < 2; ++word) {
    std::uint64_t bits = engine();
    for (int digit = 0; digit < 16; ++digit) {
      id += kHex[bits & 0xF];
      bits >>= 4;
    }
  }
  return id;
}

RequestId TakeRequestId(const std::multimap<grpc::string_ref, grpc::string_ref>& client_metadata) {
  const auto found = client_metadata.find(kRequestIdKey);
  if (found == client_metadata.end()) return {NewRequestId(), {}};
  const std::string_view sent(found->second.data(), found->second.size());
  std::string problem = RequestIdProblem(sent);
  if (problem.empty()) return {std::string(sent), {}};
  return {NewRequestId(), "the client's x-request-id was ignored: " + problem};
}

}  // namespace zermelo::server
