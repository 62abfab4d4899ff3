#include "core/forecast/netcdf_reader.h"

#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "tests/core/ocean_data.h"
#include "tests/support/test_paths.h"

namespace zermelo::core {
namespace {

using test_util::kTestNcDir;
// ncdump prints float32 values to 7 significant digits.
constexpr double kNcdumpTolerance = 1e-7;

std::optional<Result<ForecastData>> ReadOceanFile(const std::string& name) {
  return test_util::ReadOceanFile(name, [](const std::string& path) { return ReadForecast(path); });
}

std::size_t CountWater(const ForecastData& data, std::size_t k) {
  std::size_t water = 0;
  for (std::size_t j = 0; j < data.n_lat(); ++j) {
    for (std::size_t i = 0; i < data.n_lon(); ++i) water += data.IsWater(k, j, i) ? 1 : 0;
  }
  return water;
}

// Expected values: `ncdump -v lon,lat,time wa_RTOFS_global.nc` for the axes and
// `ncdump -v water_u wa_RTOFS_global.nc`, `ncdump -v water_v wa_RTOFS_global.nc` for the cells
// (flat index ((t * 38) + j) * 34 + i of the printed list; "_" is fill).
TEST(NetcdfReaderTest, ReadsRtofsSurfaceCurrents) {
  const auto loaded = ReadOceanFile("wa_RTOFS_global.nc");
  SKIP_WITHOUT_OCEAN_DATA(loaded);
  ASSERT_TRUE(loaded->ok()) << loaded->status().ToString();
  const ForecastData& data = **loaded;
  EXPECT_EQ(data.u_variable, "water_u");
  EXPECT_EQ(data.v_variable, "water_v");
  ASSERT_EQ(data.n_lon(), 34U);
  ASSERT_EQ(data.n_lat(), 38U);
  ASSERT_EQ(data.n_depth(), 1U);
  ASSERT_EQ(data.n_time(), 64U);
  EXPECT_DOUBLE_EQ(data.depth_m[0], 0.0);
  EXPECT_NEAR(data.lon_deg.front(), -126.763, 1e-4);
  EXPECT_NEAR(data.lon_deg.back(), -124.0131, 1e-4);
  EXPECT_NEAR(data.lat_deg.front(), 46.57787, 1e-4);
  EXPECT_NEAR(data.lat_deg.back(), 49.66108, 1e-4);
  EXPECT_DOUBLE_EQ(data.time_unix_s.front(), 1730084400.0);  // 2024-10-28T03:00:00Z
  EXPECT_DOUBLE_EQ(data.time_unix_s.back(), 1730764800.0);   // 2024-11-05T00:00:00Z
  EXPECT_EQ(data.u_mps.size(), 64U * 38U * 34U);
  EXPECT_NEAR(data.u_mps[data.Index(0, 0, 0, 0)], -0.1615396, kNcdumpTolerance);
  EXPECT_NEAR(data.v_mps[data.Index(0, 0, 0, 0)], 0.1739849, kNcdumpTolerance);
  EXPECT_NEAR(data.u_mps[data.Index(63, 0, 13, 23)], 0.114979, kNcdumpTolerance);
  EXPECT_NEAR(data.v_mps[data.Index(63, 0, 13, 23)], 0.06476613, kNcdumpTolerance);
  EXPECT_NEAR(data.u_mps[data.Index(31, 0, 20, 5)], -0.07822197, kNcdumpTolerance);
  EXPECT_NEAR(data.v_mps[data.Index(31, 0, 20, 5)], -0.1186401, kNcdumpTolerance);
  // (j 0, i 32) is fill (1.26765e30) at t 0 and 63: land, not a zero current.
  EXPECT_FALSE(data.IsWater(0, 0, 32));
  EXPECT_TRUE(std::isnan(data.u_mps[data.Index(0, 0, 0, 32)]));
  EXPECT_TRUE(data.IsWater(0, 0, 0));
  EXPECT_EQ(CountWater(data, 0), 841U);  // 451 of 1292 cells are fill at t 0: 34.9 % land
}

// Expected values: `ncdump -v longitude,latitude,time,depth dataset_french_coast.nc` and
// `ncdump -v uo dataset_french_coast.nc`, `ncdump -v vo dataset_french_coast.nc` (flat index
// (((t * 22) + k) * 120 + j) * 183 + i).
TEST(NetcdfReaderTest, ReadsCmemsDepthLevelsAndPolygonFill) {
  const auto loaded = ReadOceanFile("dataset_french_coast.nc");
  SKIP_WITHOUT_OCEAN_DATA(loaded);
  ASSERT_TRUE(loaded->ok()) << loaded->status().ToString();
  const ForecastData& data = **loaded;
  EXPECT_EQ(data.u_variable, "uo");
  EXPECT_EQ(data.v_variable, "vo");
  ASSERT_EQ(data.n_lon(), 183U);
  ASSERT_EQ(data.n_lat(), 120U);
  ASSERT_EQ(data.n_depth(), 22U);
  ASSERT_EQ(data.n_time(), 9U);
  EXPECT_NEAR(data.lon_deg.front(), -5.416656, 1e-5);
  EXPECT_NEAR(data.lon_deg.back(), 9.75, 1e-5);
  EXPECT_NEAR(data.lat_deg.front(), 41.33334, 1e-5);
  EXPECT_NEAR(data.lat_deg.back(), 51.25, 1e-5);
  EXPECT_NEAR(data.depth_m.front(), 0.494025, 1e-6);
  EXPECT_NEAR(data.depth_m.back(), 92.32607, 1e-4);
  EXPECT_DOUBLE_EQ(data.time_unix_s.front(), 1738800000.0);  // 2025-02-06T00:00:00Z
  EXPECT_DOUBLE_EQ(data.time_unix_s.back(), 1739491200.0);   // 2025-02-14T00:00:00Z
  EXPECT_NEAR(data.u_mps[data.Index(0, 0, 0, 170)], 0.02571538, kNcdumpTolerance);
  EXPECT_NEAR(data.v_mps[data.Index(0, 0, 0, 170)], -0.01435925, kNcdumpTolerance);
  EXPECT_NEAR(data.u_mps[data.Index(8, 0, 63, 40)], -0.09913614, kNcdumpTolerance);
  EXPECT_NEAR(data.v_mps[data.Index(8, 0, 63, 40)], 0.1151302, kNcdumpTolerance);
  EXPECT_NEAR(data.u_mps[data.Index(4, 10, 64, 33)], -0.09412578, kNcdumpTolerance);
  EXPECT_NEAR(data.v_mps[data.Index(4, 10, 64, 33)], 0.09682672, kNcdumpTolerance);
  // (j 64, i 33) has data at 15.8 m but is fill at 92.3 m: the coastline changes with depth.
  EXPECT_TRUE(data.IsWater(10, 64, 33));
  EXPECT_FALSE(data.IsWater(21, 64, 33));
  EXPECT_FALSE(data.IsWater(0, 0, 0));
  EXPECT_TRUE(std::isnan(data.u_mps[data.Index(0, 0, 0, 0)]));
  EXPECT_EQ(CountWater(data, 0), 958U);  // 21002 of 21960 surface cells are fill (95.6 %)
}

// forecast_packed.cdl: u = raw * 0.001 + 0.5, v = raw * 0.002 - 1, raw -32767 is fill.
TEST(NetcdfReaderTest, UnpacksShortsAndMasksFill) {
  const auto data = ReadForecast(kTestNcDir + "forecast_packed.nc");
  ASSERT_TRUE(data.ok()) << data.status().ToString();
  ASSERT_EQ(data->u_mps.size(), 2U * 1U * 2U * 3U);
  EXPECT_FLOAT_EQ(data->u_mps[data->Index(0, 0, 0, 0)], 0.5F);
  EXPECT_FLOAT_EQ(data->u_mps[data->Index(0, 0, 0, 1)], 0.6F);
  EXPECT_FLOAT_EQ(data->u_mps[data->Index(1, 0, 0, 0)], 0.4F);
  EXPECT_FLOAT_EQ(data->v_mps[data->Index(1, 0, 1, 1)], 0.6F);
  EXPECT_FALSE(data->IsWater(0, 0, 2));  // fill in u and v at both times
  EXPECT_FALSE(data->IsWater(0, 1, 2));  // fill in v at the second time only
  EXPECT_TRUE(std::isnan(data->u_mps[data->Index(0, 0, 1, 2)]));
  EXPECT_TRUE(data->IsWater(0, 1, 1));
  EXPECT_DOUBLE_EQ(data->time_unix_s[1] - data->time_unix_s[0], 6.0 * 3600.0);
  EXPECT_DOUBLE_EQ(data->time_unix_s[0], 1704067200.0);  // 2024-01-01T00:00:00Z
  EXPECT_GE(data->BytesHeld(), 2 * data->u_mps.size() * sizeof(float));
}

TEST(NetcdfReaderTest, NormalisesLongitudesFrom0To360) {
  const auto data = ReadForecast(kTestNcDir + "forecast_lon360.nc");
  ASSERT_TRUE(data.ok()) << data.status().ToString();
  ASSERT_EQ(data->n_lon(), 4U);
  const std::array<double, 4> expected_lon = {-120.0, -60.0, 0.0, 120.0};
  const std::array<float, 4> expected_u = {2.0F, 3.0F, 0.0F, 1.0F};  // the file's lon index
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_DOUBLE_EQ(data->lon_deg[i], expected_lon[i]);
    EXPECT_FLOAT_EQ(data->u_mps[data->Index(0, 0, 0, i)], expected_u[i]);
    EXPECT_FLOAT_EQ(data->v_mps[data->Index(0, 0, 0, i)], expected_u[i] + 10.0F);
  }
}

TEST(NetcdfReaderTest, ConvertsPositiveUpDepthToMetresDown) {
  const auto data = ReadForecast(kTestNcDir + "forecast_depth_up.nc");
  ASSERT_TRUE(data.ok()) << data.status().ToString();
  ASSERT_EQ(data->n_depth(), 3U);
  EXPECT_DOUBLE_EQ(data->depth_m[0], 0.0);
  EXPECT_DOUBLE_EQ(data->depth_m[1], 10.0);
  EXPECT_DOUBLE_EQ(data->depth_m[2], 50.0);
  EXPECT_FLOAT_EQ(data->u_mps[data->Index(0, 2, 0, 0)], 2.0F);
  EXPECT_FALSE(data->IsWater(2, 1, 1));  // missing_value below the sea floor
  EXPECT_TRUE(data->IsWater(1, 1, 1));
}

TEST(NetcdfReaderTest, ReportsMissingVelocityVariables) {
  const std::string path = kTestNcDir + "forecast_no_velocity.nc";
  const auto data = ReadForecast(path);
  ASSERT_FALSE(data.ok());
  EXPECT_EQ(data.status().code(), StatusCode::kNotFound);
  EXPECT_NE(data.status().message().find(path), std::string::npos);
  EXPECT_NE(data.status().message().find("no velocity variables"), std::string::npos);
}

TEST(NetcdfReaderTest, HonoursVariableOverrides) {
  const std::string path = kTestNcDir + "forecast_no_velocity.nc";
  const auto names = [](std::string u, std::string v) {
    ReadOptions options;
    options.u_variable = std::move(u);
    options.v_variable = std::move(v);
    return options;
  };
  const auto both = ReadForecast(path, names("thetao", "thetao"));
  ASSERT_TRUE(both.ok()) << both.status().ToString();
  EXPECT_EQ(both->u_variable, "thetao");
  const auto one = ReadForecast(path, names("thetao", ""));
  EXPECT_EQ(one.status().code(), StatusCode::kInvalidArgument);
  const auto absent = ReadForecast(path, names("uo", "vo"));
  EXPECT_EQ(absent.status().code(), StatusCode::kNotFound);
}

TEST(NetcdfReaderTest, RejectsMissingTruncatedAndNonNetcdfFilesNamingThem) {
  const std::string missing = kTestNcDir + "no_such_file.nc";
  EXPECT_EQ(ReadForecast(missing).status().code(), StatusCode::kNotFound);
  EXPECT_NE(ReadForecast(missing).status().message().find(missing), std::string::npos);
  for (const std::string& path :
       {kTestNcDir + "forecast_truncated.nc", test_paths::TestCdlDir() + "/forecast_packed.cdl"}) {
    const auto data = ReadForecast(path);
    ASSERT_FALSE(data.ok()) << path;
    EXPECT_EQ(data.status().code(), StatusCode::kInvalidArgument);
    EXPECT_NE(data.status().message().find(path), std::string::npos);
    EXPECT_NE(data.status().message().find("cannot open as netCDF"), std::string::npos)
        << data.status().message();
  }
}

// Debian's HDF5 is thread-safe, so its error printing is per thread and netCDF-C silenced only
// the thread that initialised it: a truncated netCDF-4 file read on a second thread printed
// "HDF5-DIAG: Error detected ..." to stderr, and the status said only "NetCDF: HDF error".
TEST(NetcdfReaderTest, Hdf5ErrorsOnAnyThreadComeBackInTheStatusNotOnStderr) {
  ASSERT_TRUE(ReadForecast(kTestNcDir + "forecast_packed.nc").ok());  // initialises netCDF-C here
  std::string message;
  std::string printed;
  std::thread other([&] {
    testing::internal::CaptureStderr();
    message = ReadForecast(kTestNcDir + "forecast_truncated.nc").status().message();
    printed = testing::internal::GetCapturedStderr();
  });
  other.join();
  EXPECT_EQ(printed, "");
  EXPECT_NE(message.find("HDF5: truncated file"), std::string::npos) << message;
}

// A server names its files by file name: no message may show the directory they live in.
TEST(NetcdfReaderTest, MessagesNameTheFileBySourceNameNotPath) {
  ReadOptions options;
  options.source_name = "shown.nc";
  for (const char* file : {"no_such_file.nc", "forecast_truncated.nc", "forecast_no_velocity.nc",
                           "forecast_polar_bad_proj.nc"}) {
    const std::string path = kTestNcDir + std::string(file);
    const Status status = ReadForecast(path, options).status();
    ASSERT_FALSE(status.ok()) << file;
    EXPECT_EQ(status.message().find(test_paths::TestNcDir()), std::string::npos)
        << status.message();
    EXPECT_TRUE(status.message().starts_with("shown.nc: ")) << status.message();
  }
}

// Times up to 3e300 s loaded and overflowed the Timestamp conversion downstream.
TEST(NetcdfReaderTest, RefusesTimesOutsideTheYears1900To2199NamingTheVariable) {
  for (const char* variant : {"forecast_packed_time_3e300", "forecast_packed_time_1807"}) {
    const Status status = ReadForecast(kTestNcDir + variant + ".nc").status();
    EXPECT_EQ(status.code(), StatusCode::kInvalidArgument) << variant;
    EXPECT_NE(status.message().find("time 'time' value "), std::string::npos) << status.message();
    EXPECT_NE(status.message().find("outside the years 1900 to 2199"), std::string::npos)
        << status.message();
  }
}

// A file of 1e36 m/s loaded and was planned through.
TEST(NetcdfReaderTest, RefusesVelocitiesNoOceanReachesNamingTheVariable) {
  const Status status = ReadForecast(kTestNcDir + "forecast_packed_u_1e36.nc").status();
  EXPECT_EQ(status.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(status.message().find("velocity 'u' is "), std::string::npos) << status.message();
  EXPECT_NE(status.message().find("beyond 20 m/s"), std::string::npos) << status.message();
}

// Without a _FillValue attribute, values equal to netCDF's default fill are no data, not
// -32.3 m/s of current (which the bound above would then refuse).
TEST(NetcdfReaderTest, DefaultFillValueIsNoDataWhenNoneIsDeclared) {
  const Result<ForecastData> declared = ReadForecast(kTestNcDir + "forecast_packed.nc");
  const Result<ForecastData> undeclared =
      ReadForecast(kTestNcDir + "forecast_packed_u_no_fill_attr.nc");
  ASSERT_TRUE(declared.ok()) << declared.status().ToString();
  ASSERT_TRUE(undeclared.ok()) << undeclared.status().ToString();
  EXPECT_EQ(undeclared->water_mask, declared->water_mask);
  EXPECT_TRUE(std::isnan(undeclared->u_mps[undeclared->Index(0, 0, 0, 2)]));
}

// The cache no longer serialises loads: NcFile's own mutex must keep netCDF-C (classic and
// HDF5 files alike) to one call at a time while loads of different files overlap.
TEST(NetcdfReaderTest, LoadsDifferentFilesFromSeveralThreadsAtOnce) {
  const std::array<std::string, 3> files = {kTestNcDir + "forecast_packed.nc",
                                            kTestNcDir + "forecast_depth_up.nc",
                                            kTestNcDir + "forecast_truncated.nc"};
  std::array<std::string, 3> expected;
  for (std::size_t f = 0; f < files.size(); ++f) {
    const Result<ForecastData> data = ReadForecast(files[f]);
    expected[f] = data.ok() ? std::to_string(data->u_mps.size()) : data.status().message();
  }
  std::array<int, 3> mismatches{};
  std::vector<std::thread> threads;
  threads.reserve(files.size());
  for (std::size_t f = 0; f < files.size(); ++f) {
    threads.emplace_back([&, f] {
      for (int round = 0; round < 30; ++round) {
        const Result<ForecastData> data = ReadForecast(files[f]);
        const std::string got =
            data.ok() ? std::to_string(data->u_mps.size()) : data.status().message();
        if (got != expected[f]) ++mismatches[f];
      }
    });
  }
  for (std::thread& thread : threads) thread.join();
  EXPECT_EQ(mismatches, (std::array<int, 3>{}));
}

}  // namespace
}  // namespace zermelo::core
