#include "core/forecast/decoded_size.h"

#include <cstddef>
#include <string>

#include <gtest/gtest.h>
#include <sys/resource.h>

#include "core/forecast/curvilinear_reader.h"
#include "core/forecast/netcdf_reader.h"
#include "tests/core/ocean_data.h"

namespace zermelo::core {
namespace {

using test_util::kTestNcDir;

constexpr std::size_t kMiB = std::size_t{1} << 20;

// The process's peak resident memory so far, in bytes (Linux reports ru_maxrss in KiB).
std::size_t PeakRssBytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<std::size_t>(usage.ru_maxrss) * 1024;
}

// forecast_huge_grid.nc is a few hundred KB but declares 20000 x 4000 cells (640 MB of decoded
// velocity; the old reader also held a 640 MB slab of doubles while reading). Before the check
// it loaded in full and only the cache refused it afterwards.
TEST(DecodedSizeTest, RefusesAHugeDeclaredGridBeforeAllocatingIt) {
  ReadOptions options;
  options.max_bytes = 256 * kMiB;
  const std::size_t peak_before = PeakRssBytes();
  const Status status = ReadForecast(kTestNcDir + "forecast_huge_grid.nc", options).status();
  const std::size_t peak_after = PeakRssBytes();
  EXPECT_EQ(status.code(), StatusCode::kResourceExhausted) << status.ToString();
  EXPECT_NE(status.message().find("1 times x 1 levels x 20000 x 4000 cells"), std::string::npos)
      << status.message();
  EXPECT_NE(status.message().find("more than the 256.0 MiB"), std::string::npos)
      << status.message();
  // Not a timing: the high-water mark of memory, which a read of the grid would have raised by
  // more than a gigabyte.
  EXPECT_LT(peak_after - peak_before, 64 * kMiB);
}

// A dimension longer than any forecast axis is refused by its length, before its values are read.
TEST(DecodedSizeTest, RefusesAnAxisLongerThanTheCap) {
  const Status status = ReadForecast(kTestNcDir + "forecast_long_axis.nc").status();
  EXPECT_EQ(status.code(), StatusCode::kInvalidArgument) << status.ToString();
  EXPECT_NE(status.message().find("dimension 'lon' of 'u' has " +
                                  std::to_string(kMaxAxisPoints + 1) + " points"),
            std::string::npos)
      << status.message();
}

TEST(DecodedSizeTest, EstimateCoversWhatTheLoadedForecastHolds) {
  const Result<ForecastData> regular = ReadForecast(kTestNcDir + "forecast_depth_up.nc");
  ASSERT_TRUE(regular.ok()) << regular.status().ToString();
  const auto estimate = DecodedBytes(
      {regular->n_time(), regular->n_depth(), regular->n_lat(), regular->n_lon(), false});
  ASSERT_TRUE(estimate.has_value());
  EXPECT_GE(*estimate, (regular->u_mps.size() + regular->v_mps.size()) * sizeof(float) +
                           regular->water_mask.size());
  EXPECT_LE(*estimate, regular->BytesHeld());

  const Result<CurvilinearForecastData> curvilinear =
      ReadCurvilinearForecast(kTestNcDir + "forecast_roms_sigma.nc");
  ASSERT_TRUE(curvilinear.ok()) << curvilinear.status().ToString();
  const auto curvilinear_estimate = DecodedBytes(
      {curvilinear->n_time(), curvilinear->n_depth(), curvilinear->n_y, curvilinear->n_x, true});
  ASSERT_TRUE(curvilinear_estimate.has_value());
  EXPECT_GE(*curvilinear_estimate,
            (curvilinear->u_mps.size() + curvilinear->v_mps.size()) * sizeof(float) +
                curvilinear->lon_deg.size() * 2 * sizeof(double));
  EXPECT_LE(*curvilinear_estimate, curvilinear->BytesHeld());
}

TEST(DecodedSizeTest, SizesPastSizeTAreNotAnEstimate) {
  const std::size_t big = std::size_t{1} << 40;
  EXPECT_FALSE(DecodedBytes({big, big, 1, 1, false}).has_value());
  EXPECT_FALSE(DecodedBytes({1, 1, big, big, true}).has_value());
}

}  // namespace
}  // namespace zermelo::core
