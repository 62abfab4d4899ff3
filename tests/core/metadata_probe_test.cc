// The bound on a netCDF-4 file's metadata (core/forecast/metadata_probe.h). The file is the fuzz
// finding netcdf_hdf5_global_heap_slow.nc (a mutated netCDF-4 file, 23 917 bytes): object 14 of
// its global heap collection says 2056 bytes instead of 8, which lands HDF5 1.10's heap parser on
// zero bytes, a free-space object of size 0 it never steps past. ncdump -h and h5dump loop on it
// (as the loader did, holding the netCDF mutex); the load must end with an error naming the file,
// and the next load of a good file must still run. (LoadForecast parses the file's bytes through
// LoadForecastFromMemory, the fuzz target's way in: one path.)
#include "core/forecast/metadata_probe.h"

#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/forecast/load_forecast.h"
#include "tests/support/test_paths.h"

namespace zermelo::core {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

const std::string kLooping = test_paths::TestCdlDir() + "/hdf5_global_heap_loop.nc";

std::string Bounded() {
  return "reading its netCDF-4 (HDF5) metadata did not finish within " +
         std::to_string(kMetadataProbeCpuSeconds) + " s of CPU";
}

TEST(MetadataProbeTest, AFileOnWhichHdf5LoopsIsRefusedNamingIt) {
  ReadOptions options;
  options.source_name = "looping.nc";
  const Result<ForecastGrid> from_file = LoadForecast(kLooping, options);
  ASSERT_FALSE(from_file.ok());
  EXPECT_EQ(from_file.status().code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(from_file.status().message(), StartsWith("looping.nc: " + Bounded()));

  // The netCDF mutex is free again: a good netCDF-4 file loads.
  const Result<ForecastGrid> good = LoadForecast(test_paths::TestNcDir() + "/forecast_packed4.nc");
  EXPECT_TRUE(good.ok()) << good.status().ToString();
}

// A second finding (netcdf_forecast, 23 704 bytes): a global heap object whose size sends HDF5's
// H5HG_read into a memcpy of about 1.3e17 bytes, which killed the process (the server with it).
// The child dies instead, by the signal or by the sanitizer's exit, and the load names the file.
TEST(MetadataProbeTest, AFileOnWhichHdf5CrashesIsRefusedNamingIt) {
  ReadOptions options;
  options.source_name = "crashing.nc";
  const Result<ForecastGrid> loaded =
      LoadForecast(test_paths::TestCdlDir() + "/hdf5_global_heap_overflow.nc", options);
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.status().code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(loaded.status().message(),
              StartsWith("crashing.nc: HDF5 failed reading its netCDF-4 metadata"));
  const Result<ForecastGrid> good = LoadForecast(test_paths::TestNcDir() + "/forecast_packed4.nc");
  EXPECT_TRUE(good.ok()) << good.status().ToString();
}

// A good netCDF-4 file passes the probe and loads; bytes that are not netCDF still get the
// reader's own error (the probe's failed open is left to it).
TEST(MetadataProbeTest, GoodFilesAndNonNetcdfBytesAreUnchanged) {
  const Result<ForecastGrid> good = LoadForecast(test_paths::TestNcDir() + "/forecast_packed4.nc");
  EXPECT_TRUE(good.ok()) << good.status().ToString();
  const Result<ForecastGrid> text = LoadForecastFromMemory("notes.nc", "\x89HDF but no more");
  ASSERT_FALSE(text.ok());
  EXPECT_THAT(text.status().message(), StartsWith("notes.nc: cannot open as netCDF"));
  EXPECT_THAT(text.status().message(), Not(HasSubstr("metadata")));
}

}  // namespace
}  // namespace zermelo::core
