#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/formats/webb_ddmm.h"

namespace zermelo::core {
namespace {

// Half of the last written digit, 1e-4 minute, in degrees (about 0.09 m), plus rounding slack.
constexpr double kRoundTripTolDeg = 0.5e-4 / 60.0 + 1e-12;

TEST(ExportWebbDdmmTest, DecodesTheReadmesWorkedExamples) {
  // shared/data/slocum/README.md: value = sign * (deg + min / 60).
  EXPECT_NEAR(*ParseWebbDdmm("-12406.12", WebbAxis::kLongitude, "lon"), -(124.0 + 6.12 / 60.0),
              1e-12);
  EXPECT_NEAR(*ParseWebbDdmm("-12406.12", WebbAxis::kLongitude, "lon"), -124.102, 1e-9);
  EXPECT_NEAR(*ParseWebbDdmm("4439.3", WebbAxis::kLatitude, "lat"), 44.655, 1e-9);
  EXPECT_NEAR(*ParseWebbDdmm("054.00", WebbAxis::kLongitude, "lon"), 0.9, 1e-12);
  EXPECT_NEAR(*ParseWebbDdmm("6244.05", WebbAxis::kLatitude, "lat"), 62.734167, 5e-7);
  EXPECT_NEAR(*ParseWebbDdmm("54.0", WebbAxis::kLongitude, "lon"), 0.9, 1e-12);
  EXPECT_NEAR(*ParseWebbDdmm("-07300.0", WebbAxis::kLongitude, "lon"), -73.0, 1e-12);
  EXPECT_NEAR(*ParseWebbDdmm("+4439.3", WebbAxis::kLatitude, "lat"), 44.655, 1e-9);
  EXPECT_NEAR(*DecodeWebbDdmm(-7032.0640, WebbAxis::kLongitude, "lon"), -(70.0 + 32.064 / 60.0),
              1e-12);
}

TEST(ExportWebbDdmmTest, RejectsMinutesOfSixtyAndOutOfRangeDegrees) {
  for (const char* bad : {"4460.0", "4499.99", "-12360.5", "60.0"}) {
    const Result<double> r = ParseWebbDdmm(bad, WebbAxis::kLatitude, "latitude");
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
    EXPECT_NE(r.status().message().find("minutes must be below 60"), std::string::npos)
        << r.status().message();
  }
  EXPECT_TRUE(ParseWebbDdmm("9000.0", WebbAxis::kLatitude, "latitude").ok());
  EXPECT_TRUE(ParseWebbDdmm("-9000.0", WebbAxis::kLatitude, "latitude").ok());
  for (const char* bad : {"9000.01", "-9100.0", "12000.0"}) {
    const Result<double> r = ParseWebbDdmm(bad, WebbAxis::kLatitude, "latitude");
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_NE(r.status().message().find("within +-90"), std::string::npos) << r.status().message();
  }
  EXPECT_TRUE(ParseWebbDdmm("-18000.0", WebbAxis::kLongitude, "longitude").ok());
  EXPECT_FALSE(ParseWebbDdmm("18000.01", WebbAxis::kLongitude, "longitude").ok());
  EXPECT_FALSE(ParseWebbDdmm("-18100", WebbAxis::kLongitude, "longitude").ok());
}

TEST(ExportWebbDdmmTest, RejectsTextThatIsNotOneNumber) {
  for (const char* bad : {"", "+", "12a", "1.2.3", "44 39", "nan", "inf", "--4439"}) {
    const Result<double> r = ParseWebbDdmm(bad, WebbAxis::kLatitude, "latitude");
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_EQ(r.status().message().rfind("latitude", 0), 0U) << r.status().message();
  }
}

TEST(ExportWebbDdmmTest, FormatsSignedZeroPaddedDegreesAndMinutes) {
  EXPECT_EQ(FormatWebbDdmm(44.655, WebbAxis::kLatitude), "4439.3000");
  EXPECT_EQ(FormatWebbDdmm(-124.102, WebbAxis::kLongitude), "-12406.1200");
  EXPECT_EQ(FormatWebbDdmm(0.9, WebbAxis::kLongitude), "00054.0000");
  EXPECT_EQ(FormatWebbDdmm(-0.5, WebbAxis::kLongitude), "-00030.0000");
  EXPECT_EQ(FormatWebbDdmm(-5.0 - 1.5 / 60.0, WebbAxis::kLatitude), "-0501.5000");
  // 59.99997' rounds to the next degree, never to "60.0000".
  EXPECT_EQ(FormatWebbDdmm(44.0 + 59.99997 / 60.0, WebbAxis::kLatitude), "4500.0000");
  // A value that rounds to zero loses its sign.
  EXPECT_EQ(FormatWebbDdmm(-1e-9, WebbAxis::kLatitude), "0000.0000");
}

TEST(ExportWebbDdmmTest, RoundTripsAcrossSignsAndTheZeroDegreeBand) {
  std::vector<double> values;
  for (int i = -900; i <= 900; ++i) values.push_back(i * 0.0999871);  // -89.99 .. 89.99
  for (double v : {0.0, 1e-7, 0.00083, 0.0166, 0.5, 0.99999, 1.0, 59.0 / 60.0}) {
    values.push_back(v);
    values.push_back(-v);
  }
  for (const double lat : values) {
    const std::string text = FormatWebbDdmm(lat, WebbAxis::kLatitude);
    const Result<double> back = ParseWebbDdmm(text, WebbAxis::kLatitude, "latitude");
    ASSERT_TRUE(back.ok()) << lat << " " << text << " " << back.status().message();
    EXPECT_NEAR(*back, lat, kRoundTripTolDeg) << text;
    const double lon = 2.0 * lat;
    const std::string lon_text = FormatWebbDdmm(lon, WebbAxis::kLongitude);
    const Result<double> lon_back = ParseWebbDdmm(lon_text, WebbAxis::kLongitude, "longitude");
    ASSERT_TRUE(lon_back.ok()) << lon_text;
    EXPECT_NEAR(*lon_back, lon, kRoundTripTolDeg) << lon_text;
    EXPECT_EQ(lon_text.front() == '-', *lon_back < 0.0) << lon_text;
  }
}

}  // namespace
}  // namespace zermelo::core
