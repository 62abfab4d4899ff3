// LoadForecastFromMemory: the netCDF reader over a file's bytes in memory (nc_open_mem), as the
// fuzz target reads (fuzz/netcdf_forecast_fuzz.cc), must load what LoadForecast loads from the
// file: the same code path, only the opening differs.
#include <cmath>
#include <cstddef>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <variant>

#include <gtest/gtest.h>
#include <sys/mman.h>

#include "core/forecast/curvilinear_reader.h"
#include "core/forecast/load_forecast.h"
#include "tests/core/ocean_data.h"
#include "tests/support/test_paths.h"

namespace zermelo::core {
namespace {

std::string FileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

template <typename Data>
void ExpectSame(const Data& from_file, const Data& from_memory) {
  EXPECT_EQ(from_memory.u_variable, from_file.u_variable);
  EXPECT_EQ(from_memory.time_unix_s, from_file.time_unix_s);
  EXPECT_EQ(from_memory.depth_m, from_file.depth_m);
  EXPECT_EQ(from_memory.lon_deg, from_file.lon_deg);
  EXPECT_EQ(from_memory.water_mask, from_file.water_mask);
  ASSERT_EQ(from_memory.u_mps.size(), from_file.u_mps.size());
  for (std::size_t n = 0; n < from_file.u_mps.size(); ++n) {
    // NaN on land in both: compare bit for bit through the mask instead of with ==.
    if (!std::isnan(from_file.u_mps[n])) {
      EXPECT_EQ(from_memory.u_mps[n], from_file.u_mps[n]) << n;
      EXPECT_EQ(from_memory.v_mps[n], from_file.v_mps[n]) << n;
    }
  }
}

// A regular grid (packed shorts) and a ROMS C-grid (the curvilinear reader) load the same both
// ways.
TEST(ForecastMemoryTest, LoadsWhatTheFileLoads) {
  for (const std::string name : {"forecast_packed.nc", "forecast_roms_cgrid.nc"}) {
    SCOPED_TRACE(name);
    const std::string path = test_paths::TestNcDir() + "/" + name;
    const Result<ForecastGrid> from_file = LoadForecast(path);
    ASSERT_TRUE(from_file.ok()) << from_file.status().message();
    const Result<ForecastGrid> from_memory = LoadForecastFromMemory(name, FileBytes(path));
    ASSERT_TRUE(from_memory.ok()) << from_memory.status().message();
    ASSERT_EQ(from_memory->index(), from_file->index());
    if (const auto* regular = std::get_if<std::shared_ptr<const ForecastData>>(&*from_file)) {
      const auto& memory = std::get<std::shared_ptr<const ForecastData>>(*from_memory);
      EXPECT_EQ(memory->path, name);
      ExpectSame(**regular, *memory);
    } else {
      ExpectSame(*std::get<std::shared_ptr<const CurvilinearForecastData>>(*from_file),
                 *std::get<std::shared_ptr<const CurvilinearForecastData>>(*from_memory));
    }
  }
}

// A copy of `bytes` in pages that cannot be written: a write through nc_open_mem's mutable
// pointer is a SIGSEGV.
class ReadOnlyCopy {
 public:
  explicit ReadOnlyCopy(const std::string& bytes) : size_(bytes.size()) {
    void* pages = mmap(nullptr, size_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (pages == MAP_FAILED) return;
    std::memcpy(pages, bytes.data(), size_);
    if (mprotect(pages, size_, PROT_READ) != 0) {
      munmap(pages, size_);
      return;
    }
    pages_ = static_cast<const char*>(pages);
  }
  ~ReadOnlyCopy() {
    if (pages_ != nullptr) munmap(const_cast<char*>(pages_), size_);
  }
  ReadOnlyCopy(const ReadOnlyCopy&) = delete;
  ReadOnlyCopy& operator=(const ReadOnlyCopy&) = delete;

  bool ok() const { return pages_ != nullptr; }
  std::string_view view() const { return {pages_, size_}; }

 private:
  const char* pages_ = nullptr;
  std::size_t size_;
};

// NcFile::OpenMemory reads the caller's bytes in place (no copy), trusting netCDF-C and HDF5 not
// to write to a buffer opened NC_NOWRITE: every real file (classic, 64-bit offset, netCDF-4 and
// its classic model) loads from read-only pages, and loads what netCDF-C's own file access
// (ReadForecast, then ReadCurvilinearForecast) reads from the file.
TEST(ForecastMemoryTest, RealFilesLoadFromReadOnlyBytesAsFromTheFile) {
  if (!std::filesystem::exists(test_util::kOceanDir)) {
    GTEST_SKIP() << "shared ocean data not found at " << test_util::kOceanDir;
  }
  for (const std::string name :
       {"wa_RTOFS_global.nc", "Arctic20_1to5Feb_2016.nc", "Nordic_subset.nc", "WCOFS_subset.nc",
        "dataset_french_coast.nc"}) {
    SCOPED_TRACE(name);
    const std::string path = test_util::kOceanDir + name;
    const ReadOnlyCopy bytes(FileBytes(path));
    ASSERT_TRUE(bytes.ok());
    const Result<ForecastGrid> from_memory = LoadForecastFromMemory(name, bytes.view());
    ASSERT_TRUE(from_memory.ok()) << from_memory.status().message();
    const Result<ForecastData> regular = ReadForecast(path);
    if (regular.ok()) {
      const auto* memory = std::get_if<std::shared_ptr<const ForecastData>>(&*from_memory);
      ASSERT_NE(memory, nullptr);
      ExpectSame(*regular, **memory);
      continue;
    }
    ASSERT_EQ(regular.status().code(), StatusCode::kFailedPrecondition);
    const Result<CurvilinearForecastData> curvilinear = ReadCurvilinearForecast(path);
    ASSERT_TRUE(curvilinear.ok()) << curvilinear.status().message();
    const auto* memory = std::get_if<std::shared_ptr<const CurvilinearForecastData>>(&*from_memory);
    ASSERT_NE(memory, nullptr);
    ExpectSame(*curvilinear, **memory);
  }
}

TEST(ForecastMemoryTest, RefusesBytesThatAreNotNetcdfNamingThem) {
  const Result<ForecastGrid> loaded = LoadForecastFromMemory("upload.nc", "CDF\x01 not really");
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.status().code(), StatusCode::kInvalidArgument);
  EXPECT_TRUE(loaded.status().message().starts_with("upload.nc: cannot open as netCDF"))
      << loaded.status().message();
}

}  // namespace
}  // namespace zermelo::core
