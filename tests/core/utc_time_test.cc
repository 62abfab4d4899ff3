#include "core/common/utc_time.h"

#include <cmath>
#include <optional>

#include <gtest/gtest.h>

namespace zermelo::core {
namespace {

TEST(UtcTimeTest, ParsesRfc3339AgainstKnownUnixTimes) {
  // date -u -d 2024-10-29T00:00:00Z +%s gives 1730160000.
  EXPECT_EQ(ParseRfc3339("2024-10-29T00:00:00Z"), std::optional<double>(1730160000.0));
  EXPECT_EQ(ParseRfc3339("1970-01-01T00:00:00Z"), std::optional<double>(0.0));
  EXPECT_EQ(ParseRfc3339("2024-02-29t12:30:15z"), std::optional<double>(1709209815.0));
  EXPECT_EQ(ParseRfc3339("2024-10-29 02:00:00+02:00"), std::optional<double>(1730160000.0));
  EXPECT_EQ(ParseRfc3339("2024-10-28T19:00:00-05:00"), std::optional<double>(1730160000.0));
  EXPECT_DOUBLE_EQ(*ParseRfc3339("2024-10-29T00:00:00.25Z"), 1730160000.25);
}

TEST(UtcTimeTest, RejectsWhatIsNotRfc3339) {
  for (const char* bad : {"", "2024-10-29", "2024-10-29T00:00Z", "2024-10-29T00:00:00",
                          "2024-13-01T00:00:00Z", "2023-02-29T00:00:00Z", "2024-10-29T24:00:00Z",
                          "2024-10-29T00:60:00Z", "2024-10-29T00:00:00.Z", "2024-10-29T00:00:00Z ",
                          "24-10-29T00:00:00Z", "2024-10-29T00:00:00+2:00", "yesterday"}) {
    EXPECT_FALSE(ParseRfc3339(bad).has_value()) << bad;
  }
}

TEST(UtcTimeTest, FormatsWholeSecondsAndMillisecondsAndRoundTrips) {
  EXPECT_EQ(FormatRfc3339(1730160000.0), "2024-10-29T00:00:00Z");
  EXPECT_EQ(FormatRfc3339(1730160000.25), "2024-10-29T00:00:00.250Z");
  EXPECT_EQ(FormatRfc3339(1730160000.9996), "2024-10-29T00:00:01Z");  // rounds to the ms
  EXPECT_EQ(FormatRfc3339(-1.5), "1969-12-31T23:59:58.500Z");
  for (double t : {0.0, 951782400.0, 1454328000.0, 1730303759.077}) {
    EXPECT_NEAR(*ParseRfc3339(FormatRfc3339(t)), t, 5e-4) << t;
  }
}

// Found by fuzz/rfc3339_fuzz.cc: a time axis of 3e300 s reached a cast past int64's range.
TEST(UtcTimeTest, WritesTimesBeyondTheFourDigitYearsAsNumbers) {
  EXPECT_EQ(FormatRfc3339(3e300), "3e+300 s since 1970-01-01T00:00:00Z (outside years 0000..9999)");
  EXPECT_EQ(FormatRfc3339(-1e20), "-1e+20 s since 1970-01-01T00:00:00Z (outside years 0000..9999)");
  EXPECT_EQ(FormatRfc3339(std::nan("")),
            "nan s since 1970-01-01T00:00:00Z (outside years 0000..9999)");
  EXPECT_EQ(FormatRfc3339(-62167219200.0), "0000-01-01T00:00:00Z");
  EXPECT_EQ(FormatRfc3339(253402300799.999), "9999-12-31T23:59:59.999Z");
  EXPECT_EQ(FormatRfc3339(253402300800.0),
            "253402300800 s since 1970-01-01T00:00:00Z (outside years 0000..9999)");
}

}  // namespace
}  // namespace zermelo::core
