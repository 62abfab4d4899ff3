// The bound on a netCDF-4 file's metadata (core/forecast/metadata_probe.h). The file is the fuzz
// finding netcdf_hdf5_global_heap_slow.nc (a mutated netCDF-4 file, 23 917 bytes): object 14 of
// its global heap collection says 2056 bytes instead of 8, which lands HDF5 1.10's heap parser on
// zero bytes, a free-space object of size 0 it never steps past. ncdump -h and h5dump loop on it
// (as the loader did, holding the netCDF mutex); the load must end with an error naming the file,
// and the next load of a good file must still run. (LoadForecast parses the file's bytes through
// LoadForecastFromMemory, the fuzz target's way in: one path.)
#include "core/forecast/metadata_probe.h"

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <thread>
#include <vector>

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

std::string ReadFileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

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

// A third finding (netcdf_forecast, 23 917 bytes): HDF5 fails cleanly reading a variable's
// dimension scales in the probe's walk, but the reader's attribute lookup asked again in the
// process, and the second read sent H5HG_read into a memcpy of garbage length (ASan:
// memcpy-param-overlap). A failed inquiry in the walk now refuses the file, by path and by bytes.
TEST(MetadataProbeTest, AFileWhoseMetadataHdf5CannotReadIsNotAskedAgain) {
  const std::string path = test_paths::TestCdlDir() + "/hdf5_attribute_after_failed_scales.nc";
  const std::string refused =
      "failing.nc: netCDF-C cannot read its netCDF-4 metadata (NetCDF: HDF error)";
  ReadOptions options;
  options.source_name = "failing.nc";
  const Result<ForecastGrid> loaded = LoadForecast(path, options);
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.status().code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(loaded.status().message(), StartsWith(refused));
  const Result<ForecastGrid> from_bytes = LoadForecastFromMemory("failing.nc", ReadFileBytes(path));
  ASSERT_FALSE(from_bytes.ok());
  EXPECT_THAT(from_bytes.status().message(), StartsWith(refused));
  EXPECT_THAT(ProbeFileMetadata(path, "failing.nc").message(), StartsWith(refused));
  const Result<ForecastGrid> good = LoadForecast(test_paths::TestNcDir() + "/forecast_packed4.nc");
  EXPECT_TRUE(good.ok()) << good.status().ToString();
}

// A fourth finding (netcdf_forecast, 23 782 bytes): the chunk index of `time` claims a chunk of
// 4294967295 bytes, and HDF5 allocated that much to read the axis (libFuzzer: out of memory). The
// probe's chunk check (core/forecast/chunk_index_check.h) refuses it, by path and by bytes.
TEST(MetadataProbeTest, AChunkIndexThatClaimsMoreThanTheFileIsRefused) {
  const std::string path = test_paths::TestCdlDir() + "/hdf5_chunk_index_4gib.nc";
  const std::string refused =
      "huge.nc: variable 'time': its chunks claim 4294967295 bytes, more than the file's 23782; "
      "not loaded";
  ReadOptions options;
  options.source_name = "huge.nc";
  const Result<ForecastGrid> loaded = LoadForecast(path, options);
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(loaded.status().message(), refused);
  const Result<ForecastGrid> from_bytes = LoadForecastFromMemory("huge.nc", ReadFileBytes(path));
  ASSERT_FALSE(from_bytes.ok());
  EXPECT_EQ(from_bytes.status().message(), refused);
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

// The path variant (NcFile::Open, the readers of a path) bounds the same walk.
TEST(MetadataProbeTest, TheFileVariantRefusesTheLoopingFileToo) {
  const Status probed = ProbeFileMetadata(kLooping, "looping.nc");
  EXPECT_EQ(probed.code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(probed.message(), StartsWith("looping.nc: " + Bounded()));
  EXPECT_TRUE(ProbeFileMetadata(test_paths::TestNcDir() + "/forecast_packed4.nc", "good.nc").ok());
}

// The program is started, not forked: other threads that allocate all the while (the sanitizers'
// allocator deadlocked a forked child whose parent had such threads) do not stop the probes.
TEST(MetadataProbeTest, ProbesRunWhileOtherThreadsAllocate) {
  const std::string good = ReadFileBytes(test_paths::TestNcDir() + "/forecast_packed4.nc");
  const std::string looping = ReadFileBytes(kLooping);
  std::atomic<bool> stop{false};
  constexpr int kAllocators = 3;
  std::vector<std::thread> allocators;
  allocators.reserve(kAllocators);
  for (int t = 0; t < kAllocators; ++t) {
    allocators.emplace_back([&stop] {
      while (!stop.load()) {
        constexpr int kHeld = 1000;
        std::vector<std::unique_ptr<int>> held;
        held.reserve(kHeld);  // the allocations that matter are the ints'
        for (int i = 0; i < kHeld; ++i) held.push_back(std::make_unique<int>(i));
      }
    });
  }
  for (int round = 0; round < 20; ++round) {
    EXPECT_TRUE(ProbeMemoryMetadata(good, "good.nc").ok()) << round;
  }
  const Status refused = ProbeMemoryMetadata(looping, "looping.nc");
  stop = true;
  for (std::thread& thread : allocators) thread.join();
  EXPECT_THAT(refused.message(), StartsWith("looping.nc: " + Bounded()));
}

// ZERMELO_NETCDF_PROBE names the program (each test is a process of its own: the variable is
// set before any other thread runs). A path that is no program fails the netCDF-4 load as
// INTERNAL naming the path; classic files need no probe. /bin/false, a program that exits 1,
// is taken for a crash: the verdict comes from the program named.
TEST(MetadataProbeTest, TheEnvironmentNamesTheProgramAndAMissingOneIsAnError) {
  const std::string packed4 = test_paths::TestNcDir() + "/forecast_packed4.nc";
  // NOLINTNEXTLINE(concurrency-mt-unsafe): no other thread runs yet
  ASSERT_EQ(setenv(kMetadataProbeEnvironment, "/no/such/zermelo-netcdf-probe", 1), 0);
  const Result<std::string> program = MetadataProbeProgram();
  ASSERT_FALSE(program.ok());
  EXPECT_EQ(program.status().code(), StatusCode::kInternal);
  EXPECT_THAT(program.status().message(),
              HasSubstr("/no/such/zermelo-netcdf-probe cannot be run (No such file or directory)"));
  const Result<ForecastGrid> missing = LoadForecast(packed4);
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.status().code(), StatusCode::kInternal);
  EXPECT_THAT(missing.status().message(), HasSubstr("/no/such/zermelo-netcdf-probe"));
  EXPECT_TRUE(LoadForecast(test_paths::TestNcDir() + "/forecast_packed.nc").ok());

  // NOLINTNEXTLINE(concurrency-mt-unsafe): no other thread runs
  ASSERT_EQ(setenv(kMetadataProbeEnvironment, "/bin/false", 1), 0);
  const Result<ForecastGrid> crashed = LoadForecast(packed4);
  ASSERT_FALSE(crashed.ok());
  EXPECT_THAT(crashed.status().message(),
              HasSubstr("HDF5 failed reading its netCDF-4 metadata (the check exited 1)"));

  // NOLINTNEXTLINE(concurrency-mt-unsafe): no other thread runs
  ASSERT_EQ(unsetenv(kMetadataProbeEnvironment), 0);
  EXPECT_TRUE(LoadForecast(packed4).ok());
}

}  // namespace
}  // namespace zermelo::core
