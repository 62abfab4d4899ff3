#include "core/formats/svg_text.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>

namespace zermelo::core::svg {

void AppendPx(std::string& out, double px) {
  auto tenths = static_cast<std::int64_t>(std::llround(px * 10.0));
  if (tenths < 0) {
    out += '-';
    tenths = -tenths;
  }
  out += std::to_string(tenths / 10);
  if (tenths % 10 != 0) {
    out += '.';
    out += static_cast<char>('0' + tenths % 10);
  }
}

std::string SpeedColour(double fraction) {
  // ColorBrewer YlGnBu from its fourth class on: pale enough for slack water, dark for the jet.
  static constexpr std::array<std::array<int, 3>, 6> kStops = {{{199, 233, 180},
                                                                {127, 205, 187},
                                                                {65, 182, 196},
                                                                {29, 145, 192},
                                                                {34, 94, 168},
                                                                {12, 44, 132}}};
  const double f = std::isfinite(fraction) ? std::clamp(fraction, 0.0, 1.0) : 0.0;
  const double scaled = f * static_cast<double>(kStops.size() - 1);
  const auto k = std::min(static_cast<std::size_t>(scaled), kStops.size() - 2);
  const double w = scaled - static_cast<double>(k);
  std::string out = "#";
  static constexpr std::string_view kHex = "0123456789abcdef";
  for (std::size_t c = 0; c < 3; ++c) {
    const double channel = (1.0 - w) * kStops[k][c] + w * kStops[k + 1][c];
    const auto byte = static_cast<std::size_t>(std::lround(std::clamp(channel, 0.0, 255.0)));
    out += kHex[byte / 16];
    out += kHex[byte % 16];
  }
  return out;
}

double NiceStepBelow(double limit) {
  const double power = std::pow(10.0, std::floor(std::log10(limit)));
  for (const double m : {5.0, 2.0, 1.0}) {
    if (m * power <= limit) return m * power;
  }
  return power;
}

double NiceStepAbove(double limit) {
  const double power = std::pow(10.0, std::floor(std::log10(limit)));
  for (const double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (m * power >= limit * (1.0 - 1e-12)) return m * power;
  }
  return 10.0 * power;
}

int DecimalsFor(double step) {
  for (int decimals = 0; decimals < 9; ++decimals) {
    const double scaled = step * std::pow(10.0, decimals);
    if (std::abs(scaled - std::round(scaled)) < 1e-6 * scaled) return decimals;
  }
  return 9;
}

}  // namespace zermelo::core::svg
