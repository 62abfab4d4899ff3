// Positions as pilots type them: decimal degrees, goto-file DDMM, DDMM with hemisphere letters.
#include "client/position_text.h"

#include <string>

#include <gtest/gtest.h>

#include "client/exit_codes.h"

namespace zermelo::client {
namespace {

// The UsageError's message, or "" when none was thrown.
std::string ErrorFor(const std::string& text) {
  try {
    (void)ParseLonLat("--start", text);
  } catch (const UsageError& error) {
    return error.what();
  }
  return "";
}

// Degrees and decimal minutes as decimal degrees: the definition of DDMM.
double Degrees(double degrees, double minutes) {
  return degrees + minutes / 60.0;
}

TEST(ParseLonLatTest, DecimalDegreesAreReadAsTyped) {
  const LonLat p = ParseLonLat("--start", "-124.5,48.25");
  EXPECT_DOUBLE_EQ(p.lon_deg, -124.5);
  EXPECT_DOUBLE_EQ(p.lat_deg, 48.25);
  EXPECT_FALSE(IsDdmmText("-124.5,48.25"));
  EXPECT_FALSE(IsDdmmText("100.5,0.25"));  // three digits before the point: still degrees
}

TEST(ParseLonLatTest, GotoFileDdmmIsLonLatInDegreesAndMinutes) {
  const LonLat p = ParseLonLat("--start", "-12406.12,4439.3");
  EXPECT_NEAR(p.lon_deg, -Degrees(124, 6.12), 1e-12);
  EXPECT_NEAR(p.lat_deg, Degrees(44, 39.3), 1e-12);
  EXPECT_TRUE(IsDdmmText("-12500.000,4800.000"));
  const LonLat whole = ParseLonLat("--start", "-12500.000,4800.000");
  EXPECT_DOUBLE_EQ(whole.lon_deg, -125.0);
  EXPECT_DOUBLE_EQ(whole.lat_deg, 48.0);
}

TEST(ParseLonLatTest, HemisphereLettersGiveAxisAndSignInEitherOrder) {
  const LonLat lat_first = ParseLonLat("--start", "4439.300N,12406.120W");
  EXPECT_NEAR(lat_first.lat_deg, Degrees(44, 39.3), 1e-12);
  EXPECT_NEAR(lat_first.lon_deg, -Degrees(124, 6.12), 1e-12);
  const LonLat lon_first = ParseLonLat("--start", "12406.120w,4439.300n");
  EXPECT_DOUBLE_EQ(lon_first.lat_deg, lat_first.lat_deg);
  EXPECT_DOUBLE_EQ(lon_first.lon_deg, lat_first.lon_deg);
  const LonLat south_east = ParseLonLat("--start", "3352.500S,15112.000E");
  EXPECT_NEAR(south_east.lat_deg, -Degrees(33, 52.5), 1e-12);
  EXPECT_NEAR(south_east.lon_deg, Degrees(151, 12), 1e-12);
}

TEST(ParseLonLatTest, BadInputNamesTheFlagAndTheReason) {
  EXPECT_EQ(
      ErrorFor("4875.000N,12500.000W").rfind("--start: latitude 4875: minutes must be below 60", 0),
      0U);
  EXPECT_EQ(ErrorFor("9100.000N,12500.000W").rfind("--start: latitude 9100: latitude must be", 0),
            0U);
  EXPECT_EQ(ErrorFor("4800.000N,12500.000"),
            "--start: '4800.000N,12500.000': give both "
            "hemisphere letters or neither");
  EXPECT_EQ(ErrorFor("4800N,4800S"), "--start: '4800N,4800S': one of N/S and one of E/W, please");
  EXPECT_NE(ErrorFor("48.5N,125.0W").find("with a hemisphere letter give degrees and minutes"),
            std::string::npos);
  EXPECT_NE(ErrorFor("-4800N,12500W").find("a hemisphere letter takes an unsigned DDMM"),
            std::string::npos);
  EXPECT_EQ(ErrorFor("-190,48"), "--start: longitude -190 is outside -180..180 degrees");
  EXPECT_EQ(ErrorFor("-124,95"), "--start: latitude 95 is outside -90..90 degrees");
  EXPECT_EQ(ErrorFor("-124;48").rfind("--start: '-124;48' is not LON,LAT", 0), 0U);
  EXPECT_EQ(ErrorFor("x,48"), "--start: 'x' is not a finite number (longitude, degrees)");
}

}  // namespace
}  // namespace zermelo::client
