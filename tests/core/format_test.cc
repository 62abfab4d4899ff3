#include "core/common/format.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include <gtest/gtest.h>

namespace zermelo::core {
namespace {

// printf itself, the definition FormatFixed promises to match.
std::string Printf(double value, int decimals) {
  std::array<char, 512> buffer{};
  const int n = std::snprintf(buffer.data(), buffer.size(), "%.*f", decimals, value);
  return {buffer.data(), static_cast<std::size_t>(n)};
}

TEST(FormatFixedTest, MatchesPrintf) {
  constexpr std::array kValues = {0.0,
                                  -0.0,
                                  0.3,
                                  2.5,
                                  0.125,
                                  -4.0,
                                  1e-7,
                                  123.456789,
                                  -0.00049,
                                  8.518127515,
                                  1e300,
                                  -1e300,
                                  std::numeric_limits<double>::max(),
                                  std::numeric_limits<double>::denorm_min()};
  for (const double value : kValues) {
    for (const int decimals : {0, 1, 2, 3, 6, 17}) {
      EXPECT_EQ(FormatFixed(value, decimals), Printf(value, decimals)) << value << " " << decimals;
    }
  }
}

TEST(FormatFixedTest, KnownTexts) {
  EXPECT_EQ(FormatFixed(0.3, 2), "0.30");
  EXPECT_EQ(FormatFixed(-4.0, 0), "-4");
  EXPECT_EQ(FormatFixed(2.5, 0), "2");  // round half to even, as printf
  EXPECT_EQ(FormatFixed(std::nan(""), 2), "nan");
  EXPECT_EQ(FormatFixed(-std::numeric_limits<double>::infinity(), 1), "-inf");
}

TEST(FormatFixedTest, ClampsTheDecimals) {
  EXPECT_EQ(FormatFixed(1.5, -3), "2");
  EXPECT_EQ(FormatFixed(1.0, 1000), Printf(1.0, 100));
  EXPECT_EQ(FormatFixed(-std::numeric_limits<double>::max(), 1000).size(), 1U + 309U + 1U + 100U);
}

TEST(FormatNumberTest, ShortestTextThatReadsBack) {
  EXPECT_EQ(FormatNumber(0.4), "0.4");
  EXPECT_EQ(FormatNumber(8.518127515), "8.518127515");
  EXPECT_EQ(FormatNumber(1e300), "1e+300");
}

}  // namespace
}  // namespace zermelo::core
