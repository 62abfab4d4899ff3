#include "core/forecast/reference_time.h"

#include <filesystem>
#include <optional>
#include <string>
#include <variant>

#include <gtest/gtest.h>
#include <netcdf.h>
#include <unistd.h>

#include "core/common/utc_time.h"
#include "core/forecast/file_identity.h"
#include "core/forecast/load_forecast.h"
#include "tests/core/ocean_data.h"

namespace zermelo::core {
namespace {

namespace fs = std::filesystem;
using test_util::kOceanDir;
using test_util::kTestNcDir;

// The reference time LoadForecast gave the file, whichever grid kind it is.
ReferenceTime ReferenceOf(const ForecastGrid& grid) {
  return std::visit([](const auto& data) { return data->reference; }, grid);
}
std::optional<FileIdentity> FileOf(const ForecastGrid& grid) {
  return std::visit([](const auto& data) { return data->file; }, grid);
}
double FirstTime(const ForecastGrid& grid) {
  return TimeSteps(grid).front();
}

// What ncdump shows, read straight through netCDF-C: a text attribute of `var` (NC_GLOBAL for
// the file's own).
std::string RawText(int ncid, int var, const char* name) {
  std::size_t length = 0;
  if (nc_inq_attlen(ncid, var, name, &length) != NC_NOERR) return {};
  std::string text(length, '\0');
  if (nc_get_att_text(ncid, var, name, text.data()) != NC_NOERR) return {};
  return text;
}

double Utc(const char* rfc3339) {
  return ParseRfc3339(rfc3339).value();
}

class RealFileTest : public ::testing::Test {
 protected:
  // LoadForecast on the shared file, or nullopt (the test skips) when the data is absent.
  static std::optional<ForecastGrid> Load(const std::string& name) {
    if (!fs::exists(kOceanDir + name)) return std::nullopt;
    Result<ForecastGrid> grid = LoadForecast(kOceanDir + name);
    EXPECT_TRUE(grid.ok()) << grid.status().ToString();
    if (!grid.ok()) return std::nullopt;
    return std::move(grid).value();
  }
  static int Open(const std::string& name) {
    int ncid = -1;
    EXPECT_EQ(nc_open((kOceanDir + name).c_str(), NC_NOWRITE, &ncid), NC_NOERR);
    return ncid;
  }
};

// MET Norway's Arctic-20km: the CF variable forecast_reference_time (seconds since 1970), which
// wins over its global attribute of the same name (that one says 00Z on the 2nd, the run's
// production cycle; the variable is the start of the averaged fields the file holds).
TEST_F(RealFileTest, ArcticFromTheCfVariable) {
  const auto grid = Load("Arctic20_1to5Feb_2016.nc");
  SKIP_WITHOUT_OCEAN_DATA(grid);
  const int ncid = Open("Arctic20_1to5Feb_2016.nc");
  int var = -1;
  ASSERT_EQ(nc_inq_varid(ncid, "forecast_reference_time", &var), NC_NOERR);
  double raw = 0.0;
  ASSERT_EQ(nc_get_var_double(ncid, var, &raw), NC_NOERR);
  EXPECT_EQ(RawText(ncid, var, "units"), "seconds since 1970-01-01 00:00:00");
  EXPECT_EQ(RawText(ncid, var, "standard_name"), "forecast_reference_time");
  nc_close(ncid);

  const ReferenceTime reference = ReferenceOf(*grid);
  EXPECT_EQ(reference.source, ReferenceTimeSource::kCfVariable);
  EXPECT_EQ(reference.detail, "variable forecast_reference_time");
  ASSERT_TRUE(reference.unix_s.has_value());
  EXPECT_EQ(*reference.unix_s, raw);  // seconds since the epoch: the value itself
  EXPECT_EQ(*reference.unix_s, Utc("2016-02-01T12:00:00Z"));
  EXPECT_LE(*reference.unix_s, FirstTime(*grid));  // a run starts before its steps
}

// NOMADS' RTOFS served by GrADS: time:grads_min is the run's 00Z; the file's first step is the
// +3 h one (the subset dropped the analysis step: 64 of grads_size 65).
TEST_F(RealFileTest, RtofsFromGradsMin) {
  const auto grid = Load("wa_RTOFS_global.nc");
  SKIP_WITHOUT_OCEAN_DATA(grid);
  const int ncid = Open("wa_RTOFS_global.nc");
  int var = -1;
  ASSERT_EQ(nc_inq_varid(ncid, "time", &var), NC_NOERR);
  EXPECT_EQ(RawText(ncid, var, "grads_min"), "00z28oct2024");
  nc_close(ncid);

  const ReferenceTime reference = ReferenceOf(*grid);
  EXPECT_EQ(reference.source, ReferenceTimeSource::kGradsStart);
  EXPECT_EQ(reference.detail, "time:grads_min");
  ASSERT_TRUE(reference.unix_s.has_value());
  EXPECT_EQ(*reference.unix_s, Utc("2024-10-28T00:00:00Z"));
  EXPECT_EQ(FirstTime(*grid) - *reference.unix_s, 3 * 3600.0);
}

// Files that name no run: their time units count from an epoch years before the data (1970,
// 1950, WCOFS' 2016-01-01 for data in 2024), and their names hold no date.
TEST_F(RealFileTest, UnknownWhenNothingNamesTheRun) {
  for (const auto& [name, axis] :
       {std::pair{"Nordic_subset.nc", "ocean_time"}, std::pair{"WCOFS_subset.nc", "ocean_time"},
        std::pair{"dataset_french_coast.nc", "time"}}) {
    SCOPED_TRACE(name);
    const auto grid = Load(name);
    SKIP_WITHOUT_OCEAN_DATA(grid);
    const int ncid = Open(name);
    int var = -1;
    ASSERT_EQ(nc_inq_varid(ncid, axis, &var), NC_NOERR);
    const std::string units = RawText(ncid, var, "units");
    nc_close(ncid);
    // The origin, read by hand from "<unit> since YYYY-MM-DD[ hh:mm:ss]".
    const std::string date = units.substr(units.find(" since ") + 7, 10);
    const double origin = Utc((date + "T00:00:00Z").c_str());
    EXPECT_GT(FirstTime(*grid) - origin, 16 * 86400.0) << units;
    EXPECT_EQ(ReferenceOf(*grid), ReferenceTime{});
  }
}

// A file's name gives the cycle when its contents do not: Nordic_subset under a dated name.
TEST_F(RealFileTest, FromTheFileName) {
  if (!fs::exists(kOceanDir + "Nordic_subset.nc")) GTEST_SKIP() << "no shared ocean data";
  const fs::path dir = fs::temp_directory_path() / ("zermelo_cycle_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path copy = dir / "Nordic-4km_20160202T12.nc";
  fs::copy_file(kOceanDir + "Nordic_subset.nc", copy, fs::copy_options::overwrite_existing);
  const Result<ForecastGrid> grid = LoadForecast(copy.string());
  ASSERT_TRUE(grid.ok()) << grid.status().ToString();
  const ReferenceTime reference = ReferenceOf(*grid);
  EXPECT_EQ(reference.source, ReferenceTimeSource::kFileName);
  EXPECT_EQ(reference.unix_s, Utc("2016-02-02T12:00:00Z"));
  // The version read is the file's stat.
  EXPECT_EQ(FileOf(*grid), IdentifyFile(copy.string()));
  fs::remove_all(dir);
}

TEST(ReferenceTimeFiles, GlobalAttributeOverAnEpochOrigin) {
  const Result<ForecastGrid> grid = LoadForecast(kTestNcDir + "forecast_cycle_attribute.nc");
  ASSERT_TRUE(grid.ok()) << grid.status().ToString();
  const ReferenceTime reference = ReferenceOf(*grid);
  EXPECT_EQ(reference.source, ReferenceTimeSource::kGlobalAttribute);
  EXPECT_EQ(reference.detail, "global attribute forecast_reference_time");
  EXPECT_EQ(reference.unix_s, Utc("2016-02-01T12:00:00Z"));
  EXPECT_EQ(FirstTime(*grid), Utc("2016-02-01T18:00:00Z"));
}

TEST(ReferenceTimeFiles, TimeUnitsOriginWhenTheDataStartsThere) {
  const Result<ForecastGrid> grid = LoadForecast(kTestNcDir + "forecast_cycle_origin.nc");
  ASSERT_TRUE(grid.ok()) << grid.status().ToString();
  const ReferenceTime reference = ReferenceOf(*grid);
  EXPECT_EQ(reference.source, ReferenceTimeSource::kTimeUnitsOrigin);
  EXPECT_EQ(reference.detail, "time:units origin");
  EXPECT_EQ(reference.unix_s, Utc("2016-02-01T06:00:00Z"));
}

TEST(ReferenceTimeFromFileName, DatesAndHours) {
  EXPECT_EQ(ReferenceTimeFromFileName("rtofs_20160201.nc"), Utc("2016-02-01T00:00:00Z"));
  EXPECT_EQ(ReferenceTimeFromFileName("x_2016-02-01T12.nc"), Utc("2016-02-01T12:00:00Z"));
  EXPECT_EQ(ReferenceTimeFromFileName("avg_20160201_06.nc"), Utc("2016-02-01T06:00:00Z"));
  EXPECT_EQ(ReferenceTimeFromFileName("m20160201T1230Z.nc"), Utc("2016-02-01T12:30:00Z"));
  EXPECT_EQ(ReferenceTimeFromFileName("Arctic20_1to5Feb_2016.nc"), std::nullopt);
  // Part of a longer number, a day that does not exist, no date at all.
  EXPECT_EQ(ReferenceTimeFromFileName("run120160201.nc"), std::nullopt);
  EXPECT_EQ(ReferenceTimeFromFileName("f_20160230.nc"), std::nullopt);
  EXPECT_EQ(ReferenceTimeFromFileName("Nordic_subset.nc"), std::nullopt);
  // An hour past 23 is no hour: the date alone.
  EXPECT_EQ(ReferenceTimeFromFileName("f_20160201_99.nc"), Utc("2016-02-01T00:00:00Z"));
}

TEST(ParseGradsTime, Forms) {
  EXPECT_EQ(ParseGradsTime("00z28oct2024"), Utc("2024-10-28T00:00:00Z"));
  EXPECT_EQ(ParseGradsTime("12:30Z1JAN2016"), Utc("2016-01-01T12:30:00Z"));
  EXPECT_EQ(ParseGradsTime("5feb2016"), Utc("2016-02-05T00:00:00Z"));
  EXPECT_EQ(ParseGradsTime("24z28oct2024"), std::nullopt);
  EXPECT_EQ(ParseGradsTime("00z31feb2024"), std::nullopt);
  EXPECT_EQ(ParseGradsTime("00z28xyz2024"), std::nullopt);
  EXPECT_EQ(ParseGradsTime(""), std::nullopt);
}

TEST(ParseAttributeTime, DatesAndEpochSeconds) {
  EXPECT_EQ(ParseAttributeTime("1454371200"), Utc("2016-02-02T00:00:00Z"));
  EXPECT_EQ(ParseAttributeTime("2016-02-01 12:00:00"), Utc("2016-02-01T12:00:00Z"));
  EXPECT_EQ(ParseAttributeTime("2016-02-01T12:00Z"), Utc("2016-02-01T12:00:00Z"));
  EXPECT_EQ(ParseAttributeTime("2016-02-01T12:00+02:00"), std::nullopt);  // not UTC
  EXPECT_EQ(ParseAttributeTime("yesterday"), std::nullopt);
  EXPECT_EQ(ParseAttributeTime(""), std::nullopt);
}

TEST(IsPlausibleCycleOrigin, WithinSixteenDaysBeforeTheData) {
  const double origin = Utc("2016-02-01T00:00:00Z");
  EXPECT_TRUE(IsPlausibleCycleOrigin(origin, origin));
  EXPECT_TRUE(IsPlausibleCycleOrigin(origin, origin + 16 * 86400.0));
  EXPECT_FALSE(IsPlausibleCycleOrigin(origin, origin + 16 * 86400.0 + 1.0));
  EXPECT_FALSE(IsPlausibleCycleOrigin(origin, origin - 1.0));
}

}  // namespace
}  // namespace zermelo::core
