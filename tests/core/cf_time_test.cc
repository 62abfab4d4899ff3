#include "core/forecast/cf_time.h"

#include <gtest/gtest.h>

namespace zermelo::core {
namespace {

double ToUnix(std::string_view units, double value, std::string_view calendar = {}) {
  const auto parsed = ParseCfTimeUnits("time", units, calendar);
  EXPECT_TRUE(parsed.ok()) << parsed.status().ToString();
  return parsed.ok() ? parsed->ToUnixSeconds(value) : 0.0;
}

// Unix times below are from `date -u -d '<date>' +%s`.
TEST(CfTimeTest, ParsesTheUnitsOfTheRealForecastFiles) {
  // Arctic20 / Nordic: seconds since 1970-01-01 00:00:00; 2016-02-01 12:00 UTC.
  EXPECT_DOUBLE_EQ(ToUnix("seconds since 1970-01-01 00:00:00", 1454328000.0), 1454328000.0);
  // WCOFS: seconds since 2016-01-01 00:00:00 (2016-01-01 = 1451606400).
  EXPECT_DOUBLE_EQ(ToUnix("seconds since 2016-01-01 00:00:00", 3600.0), 1451610000.0);
  // RTOFS: 8702.125 days since 2000-12-31 = 2024-10-28 03:00 UTC.
  EXPECT_DOUBLE_EQ(ToUnix("days since 2000-12-31 00:00:00", 8702.125), 1730084400.0);
  // CMEMS: 658320 hours since 1950-01-01 = 2025-02-06 00:00 UTC.
  EXPECT_DOUBLE_EQ(ToUnix("hours since 1950-01-01", 658320.0, "gregorian"), 1738800000.0);
}

TEST(CfTimeTest, AcceptsIsoFormsAndUtcZones) {
  const double expected = 1704067200.0 + 90.0 * 60.0;  // 2024-01-01 01:30 UTC
  EXPECT_DOUBLE_EQ(ToUnix("minutes since 2024-01-01T00:00:00Z", 90.0), expected);
  EXPECT_DOUBLE_EQ(ToUnix("minutes since 2024-01-01 00:00:00+00:00", 90.0), expected);
  EXPECT_DOUBLE_EQ(ToUnix("minutes since 2024-01-01 00:00", 90.0), expected);
  EXPECT_DOUBLE_EQ(ToUnix("Minutes since 2024-01-01 01:30:00 UTC", 0.0), expected);
  EXPECT_DOUBLE_EQ(ToUnix("hours since 2024-01-01T01:30:00Z", 0.0, "proleptic_gregorian"),
                   expected);
  EXPECT_DOUBLE_EQ(ToUnix("seconds since 2024-1-1", 5400.0, "standard"), expected);
}

TEST(CfTimeTest, RoundTripsThroughUnixSeconds) {
  const auto units = ParseCfTimeUnits("time", "days since 2000-12-31 00:00:00");
  ASSERT_TRUE(units.ok());
  for (double value : {-1000.25, 0.0, 8702.125, 8710.0, 40000.5}) {
    EXPECT_NEAR(units->FromUnixSeconds(units->ToUnixSeconds(value)), value, 1e-9);
  }
}

TEST(CfTimeTest, RejectsUnsupportedUnitsAndCalendarsNamingVariableAndText) {
  struct Case {
    const char* units;
    const char* calendar;
    const char* text;
  };
  for (const Case& c : {Case{"months since 2000-01-01", "", "months since"},
                        Case{"days since 2000-01-01", "360_day", "360_day"},
                        Case{"days since 2000-01-01", "noleap", "noleap"},
                        Case{"days after 2000-01-01", "", "days after"},
                        Case{"days since 2000-13-01", "", "2000-13-01"},
                        Case{"days since 2000-01-01 00:00:00+01:00", "", "+01:00"},
                        Case{"days since yesterday", "", "yesterday"}, Case{"", "", "''"}}) {
    const auto parsed = ParseCfTimeUnits("ocean_time", c.units, c.calendar);
    ASSERT_FALSE(parsed.ok()) << c.units << " / " << c.calendar;
    EXPECT_EQ(parsed.status().code(), StatusCode::kInvalidArgument);
    EXPECT_NE(parsed.status().message().find("'ocean_time'"), std::string::npos);
    EXPECT_NE(parsed.status().message().find(c.text), std::string::npos)
        << parsed.status().message();
  }
}

// A fuzz finding (fuzz/corpus/cf_time/negative_year): the reference date's numbers are digits; a
// sign made "-321-1-2" the year -321, which no RFC 3339 time (years 0000..9999) can write back.
TEST(CfTimeTest, RejectsSignedNumbersInTheReferenceDate) {
  for (const char* units : {"days since -321-1-2 00:00:00", "days since 2000--1-01",
                            "days since 2000-01--1", "hours since 2000-01-01 -1:00"}) {
    const auto parsed = ParseCfTimeUnits("time", units, "");
    ASSERT_FALSE(parsed.ok()) << units;
    EXPECT_EQ(parsed.status().code(), StatusCode::kInvalidArgument) << units;
  }
  EXPECT_TRUE(ParseCfTimeUnits("time", "days since 321-1-2 00:00:00", "").ok());
}

}  // namespace
}  // namespace zermelo::core
