#include "core/common/format.h"

#include <algorithm>
#include <array>
#include <charconv>

namespace zermelo::core {

std::string FormatNumber(double value) {
  std::array<char, 32> buffer{};
  const auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return error == std::errc() ? std::string(buffer.data(), end) : std::string("?");
}

std::string FormatFixed(double value, int decimals) {
  // The largest double has 309 digits before the point: 512 holds it with 100 decimals.
  std::array<char, 512> buffer{};
  const auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value,
                                          std::chars_format::fixed, std::clamp(decimals, 0, 100));
  return error == std::errc() ? std::string(buffer.data(), end) : std::string("?");
}

}  // namespace zermelo::core
