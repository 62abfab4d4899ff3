#include "client/time_text.h"

#include <cmath>

#include <gtest/gtest.h>

namespace zermelo::client {
namespace {

TEST(ParseNumberTest, AcceptsFiniteNumbersOnly) {
  EXPECT_EQ(ParseNumber("0.3"), 0.3);
  EXPECT_EQ(ParseNumber("-124.5"), -124.5);
  EXPECT_EQ(ParseNumber(" +1e3 "), 1000.0);
  EXPECT_FALSE(ParseNumber("nan"));
  EXPECT_FALSE(ParseNumber("inf"));
  EXPECT_FALSE(ParseNumber(""));
  EXPECT_FALSE(ParseNumber("1.5x"));
  EXPECT_FALSE(ParseNumber("1,5"));
}

TEST(Rfc3339Test, ParsesUtcAndOffsets) {
  const auto utc = ParseRfc3339("2024-10-29T00:00:00Z");
  ASSERT_TRUE(utc);
  EXPECT_EQ(utc->seconds(), 1730160000);
  const auto offset = ParseRfc3339("2024-10-29T02:00:00+02:00");
  ASSERT_TRUE(offset);
  EXPECT_EQ(offset->seconds(), 1730160000);
  EXPECT_FALSE(ParseRfc3339("2024-10-29"));
  EXPECT_FALSE(ParseRfc3339("29/10/2024 00:00"));
  EXPECT_FALSE(ParseRfc3339("2024-13-29T00:00:00Z"));
}

TEST(Rfc3339Test, FormatsWholeSecondsRounded) {
  google::protobuf::Timestamp time;
  time.set_seconds(1730374425);  // 2024-10-31T11:33:45Z
  time.set_nanos(600000000);
  EXPECT_EQ(FormatRfc3339(time), "2024-10-31T11:33:46Z");
  time.set_nanos(0);
  EXPECT_EQ(FormatRfc3339(time), "2024-10-31T11:33:45Z");
}

TEST(DurationTest, ParsesUnitsAndPlainSeconds) {
  EXPECT_EQ(ParseDurationSeconds("1h"), 3600.0);
  EXPECT_EQ(ParseDurationSeconds("30min"), 1800.0);
  EXPECT_EQ(ParseDurationSeconds("90s"), 90.0);
  EXPECT_EQ(ParseDurationSeconds("600"), 600.0);
  EXPECT_EQ(ParseDurationSeconds("1h30min"), 5400.0);
  EXPECT_EQ(ParseDurationSeconds("1.5h"), 5400.0);
  EXPECT_EQ(ParseDurationSeconds("2d"), 172800.0);
  EXPECT_FALSE(ParseDurationSeconds(""));
  EXPECT_FALSE(ParseDurationSeconds("1 week"));
  EXPECT_FALSE(ParseDurationSeconds("h"));
  EXPECT_FALSE(ParseDurationSeconds("1hh"));
  EXPECT_FALSE(ParseDurationSeconds("nan"));
}

TEST(DurationTest, PrintsTravelTimes) {
  EXPECT_EQ(FormatTravelTime(3 * 86400 + 11 * 3600 + 24 * 60 + 10), "3 d 11 h 24 min");
  EXPECT_EQ(FormatTravelTime(2 * 3600 + 5 * 60), "2 h 5 min");
  EXPECT_EQ(FormatTravelTime(12 * 60 + 30), "12 min 30 s");
  EXPECT_EQ(FormatTravelTime(45.4), "45 s");
  EXPECT_EQ(FormatTravelTime(86400), "1 d 0 h 0 min");
}

TEST(DurationTest, RoundTripsThroughProtoDuration) {
  const google::protobuf::Duration duration = ToDuration(5400.25);
  EXPECT_EQ(duration.seconds(), 5400);
  EXPECT_EQ(duration.nanos(), 250000000);
  EXPECT_DOUBLE_EQ(ToSeconds(duration), 5400.25);
  EXPECT_EQ(FormatFieldTime(8.518127515), "8.5181");
}

}  // namespace
}  // namespace zermelo::client
