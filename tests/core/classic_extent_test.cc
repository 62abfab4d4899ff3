#include "core/forecast/classic_extent.h"

#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "core/forecast/netcdf_reader.h"
#include "tests/core/ocean_data.h"

namespace zermelo::core {
namespace {

using test_util::kOceanDir;
using test_util::kTestNcDir;

// forecast_packed in every classic kind, fixed-size and with record (unlimited-time) variables.
const std::array<const char*, 6> kClassicCopies = {
    "forecast_packed_cdf1_fixed", "forecast_packed_cdf1_rec",   "forecast_packed_cdf2_fixed",
    "forecast_packed_cdf2_rec",   "forecast_packed_cdf5_fixed", "forecast_packed_cdf5_rec",
};

// netCDF-C writes a file exactly as long as its data (forecast_packed's last values fill whole
// 4-byte words, so there is no trailing padding): the parse must land on the file's size.
TEST(ClassicExtentTest, DataEndOfWholeFilesIsTheirSize) {
  for (const char* copy : kClassicCopies) {
    const std::string path = kTestNcDir + copy + ".nc";
    std::ifstream in(path, std::ios::binary);
    ASSERT_TRUE(in) << path;
    const Result<std::uint64_t> end = ClassicDataEnd(in, copy);
    ASSERT_TRUE(end.ok()) << end.status().ToString();
    EXPECT_EQ(*end, std::filesystem::file_size(path)) << copy;
    EXPECT_TRUE(ReadForecast(path).ok()) << copy;
  }
}

// Before the check, each of these loaded: netCDF-C gave 0 for the missing last value.
TEST(ClassicExtentTest, RefusesClassicFilesOneByteShort) {
  for (const char* copy : kClassicCopies) {
    const std::string path = kTestNcDir + copy + "_short.nc";
    const Result<ForecastData> data = ReadForecast(path);
    ASSERT_FALSE(data.ok()) << copy;
    EXPECT_EQ(data.status().code(), StatusCode::kInvalidArgument);
    EXPECT_NE(data.status().message().find("truncated"), std::string::npos)
        << data.status().message();
    EXPECT_NE(data.status().message().find("(1 missing)"), std::string::npos)
        << data.status().message();
  }
}

// The review's case: the real RTOFS file (CDF-1, time unlimited) short by 100 bytes loaded.
TEST(ClassicExtentTest, RefusesTheRtofsFileShortBy100Bytes) {
  const std::filesystem::path source = kOceanDir + "wa_RTOFS_global.nc";
  if (!std::filesystem::exists(source)) GTEST_SKIP() << "shared ocean data not found";
  const std::filesystem::path copy =
      std::filesystem::temp_directory_path() /
      ("zermelo_rtofs_short_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
       ".nc");
  std::filesystem::copy_file(source, copy, std::filesystem::copy_options::overwrite_existing);
  std::filesystem::permissions(copy, std::filesystem::perms::owner_write,
                               std::filesystem::perm_options::add);
  std::filesystem::resize_file(copy, std::filesystem::file_size(source) - 100);
  ReadOptions options;
  options.source_name = "wa_RTOFS_global.nc";
  const Status status = ReadForecast(copy.string(), options).status();
  std::filesystem::remove(copy);
  EXPECT_EQ(status.code(), StatusCode::kInvalidArgument);
  EXPECT_TRUE(status.message().starts_with("wa_RTOFS_global.nc: truncated")) << status.message();
  EXPECT_NE(status.message().find("(100 missing)"), std::string::npos) << status.message();
}

TEST(ClassicExtentTest, RefusesWhatIsNotAClassicHeader) {
  for (const std::string& bytes :
       {std::string("CDF"), std::string("CDF\x03xxxxxxxx", 12), std::string("\x89HDF\r\n\x1a\n", 8),
        // CDF-1, 0 records, a dimension list of 1000 with no entries
        std::string("CDF\x01\0\0\0\0\0\0\0\x0a\0\0\x03\xe8", 16)}) {
    std::istringstream in(bytes);
    const Result<std::uint64_t> end = ClassicDataEnd(in, "x.nc");
    EXPECT_EQ(end.status().code(), StatusCode::kInvalidArgument);
    EXPECT_EQ(
        end.status().message(),
        "x.nc: cannot open as netCDF (not a netCDF file, truncated or unreadable): its classic "
        "header does not parse");
  }
}

}  // namespace
}  // namespace zermelo::core
