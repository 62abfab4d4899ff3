#include "server/forecast_pages.h"

#include <algorithm>
#include <iterator>
#include <optional>
#include <string_view>

#include "server/request_conversion.h"

namespace zermelo::server {
namespace {

constexpr std::string_view kHexDigits = "0123456789abcdef";

std::optional<std::string> FromHex(const std::string& hex) {
  if (hex.size() % 2 != 0) return std::nullopt;
  std::string bytes;
  bytes.reserve(hex.size() / 2);
  for (std::size_t i = 0; i < hex.size(); i += 2) {
    const std::size_t high = kHexDigits.find(hex[i]);
    const std::size_t low = kHexDigits.find(hex[i + 1]);
    if (high == std::string_view::npos || low == std::string_view::npos) return std::nullopt;
    bytes.push_back(static_cast<char>((high << 4) | low));
  }
  return bytes;
}

}  // namespace

std::string ForecastPageToken(const std::string& last_id) {
  std::string hex;
  hex.reserve(2 * last_id.size());
  for (const char c : last_id) {
    const auto byte = static_cast<unsigned char>(c);
    hex.push_back(kHexDigits[byte >> 4]);
    hex.push_back(kHexDigits[byte & 0xf]);
  }
  return hex;
}

core::Status FillForecastPage(const std::map<std::string, v1::Forecast>& all, int page_size,
                              const std::string& page_token, v1::ListForecastsResponse* out) {
  if (page_size < 0) {
    return core::InvalidArgument("page_size: must be 0 (the default, " +
                                 std::to_string(kDefaultForecastPageSize) + ") or more (got " +
                                 std::to_string(page_size) + ")");
  }
  const int size =
      page_size == 0 ? kDefaultForecastPageSize : std::min(page_size, kMaxForecastPageSize);
  auto next = all.begin();
  if (!page_token.empty()) {
    const std::optional<std::string> after = FromHex(page_token);
    if (!after || after->empty() || !CheckForecastId(*after, "page_token").ok()) {
      return core::InvalidArgument(
          "page_token: not a token this server issued (pass an earlier response's "
          "next_page_token, or none for the first page)");
    }
    next = all.upper_bound(*after);
  }
  for (int taken = 0; taken < size && next != all.end(); ++taken, ++next) {
    *out->add_forecasts() = next->second;
  }
  if (next != all.end()) out->set_next_page_token(ForecastPageToken(std::prev(next)->first));
  return core::OkStatus();
}

}  // namespace zermelo::server
