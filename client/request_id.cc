#include "client/request_id.h"

#include <cstdint>
#include <random>

#include "client/exit_codes.h"

namespace zermelo::client {

std::string NewRequestId() {
  std::random_device device;
  std::seed_seq seed{device(), device(), device(), device()};
  std::mt19937_64 engine(seed);
  static constexpr std::string_view kHex = "0123456789abcdef";
  std::string id;
  for (int word = 0; word < 2; ++word) {
    std::uint64_t bits = engine();
    for (int digit = 0; digit < 16; ++digit) {
      id += kHex[bits & 0xF];
      bits >>= 4;
    }
  }
  return id;
}

std::string ChooseRequestId(const std::string& flag_value) {
  if (flag_value.empty()) return NewRequestId();
  if (flag_value.size() > 128) {
    throw UsageError("--request-id: at most 128 bytes (got " + std::to_string(flag_value.size()) +
                     ")");
  }
  for (const char c : flag_value) {
    if (c < 0x20 || c > 0x7E) {
      throw UsageError("--request-id: only printable ASCII characters are allowed");
    }
  }
  return flag_value;
}

std::string RequestIdOf(const grpc::ClientContext& context, const std::string& sent) {
  const auto& trailers = context.GetServerTrailingMetadata();
  const auto found = trailers.find(kRequestIdKey);
  if (found == trailers.end()) return sent;
  return {found->second.data(), found->second.size()};
}

}  // namespace zermelo::client
