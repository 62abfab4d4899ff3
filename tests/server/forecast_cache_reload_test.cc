// ForecastCache and files replaced on disk: a new version (size, modification time, inode, a
// retargeted symlink) is read again on its next use; an unchanged one is not; a copy still held
// keeps its bytes in the account until it is let go.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "core/forecast/file_identity.h"
#include "core/forecast/forecast_data.h"
#include "server/forecast_cache.h"
#include "tests/server/temp_dir.h"

namespace zermelo::server {
namespace {

namespace fs = std::filesystem;

// A loader whose grid holds as many floats as the file has bytes: a grid tells which version
// of the file it was read from.
// A file of this size fails to load, as a truncated one does.
constexpr std::uintmax_t kBroken = 777;

class FileSizedLoader {
 public:
  ForecastLoader loader() {
    return [this](const CatalogEntry& entry) -> core::Result<core::ForecastGrid> {
      ++calls_;
      if (fs::file_size(entry.path) == kBroken) {
        return core::InvalidArgument(entry.file_name + ": truncated (the test's broken version)");
      }
      auto data = std::make_shared<core::ForecastData>();
      data->u_mps.assign(static_cast<std::size_t>(fs::file_size(entry.path)), 0.5F);
      return core::ForecastGrid(std::shared_ptr<const core::ForecastData>(std::move(data)));
    };
  }
  int calls() const { return calls_; }

 private:
  int calls_ = 0;  // Get() only: one thread
};

std::size_t Floats(const CachedForecast& forecast) {
  return std::get<std::shared_ptr<const core::ForecastData>>(forecast.grid)->u_mps.size();
}

void Write(const fs::path& path, std::size_t bytes, char fill) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << std::string(bytes, fill);
}

class CacheReloadTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_FALSE(dir_.path().empty());
    path_ = dir_.path() / "f.nc";
    Write(path_, 1000, 'a');
  }
  CatalogEntry Entry() const { return {"f", "f.nc", path_}; }

  test_util::TempDir dir_;
  fs::path path_;
  FileSizedLoader fake_;
  ForecastCache cache_{std::size_t{1} << 30, fake_.loader()};
};

TEST_F(CacheReloadTest, AnUnchangedFileIsServedFromMemory) {
  ASSERT_TRUE(cache_.Get(Entry()).ok());
  const core::Result<CacheGetResult> again = cache_.Get(Entry());
  ASSERT_TRUE(again.ok());
  EXPECT_FALSE(again->loaded_now);
  EXPECT_EQ(fake_.calls(), 1);
  EXPECT_EQ(again->forecast->file, core::IdentifyFile(path_.string()));
  EXPECT_NE(cache_.FindCurrent("f"), nullptr);
}

TEST_F(CacheReloadTest, ARenamedOverFileIsReadAgainAndTheHolderKeepsTheOldCopy) {
  std::shared_ptr<const CachedForecast> held = cache_.Get(Entry())->forecast;  // a plan under way
  ASSERT_NE(held, nullptr);
  const std::size_t old_bytes = held->bytes;

  Write(dir_.path() / "new.part", 3000, 'b');
  fs::rename(dir_.path() / "new.part", path_);
  EXPECT_EQ(cache_.FindCurrent("f"), nullptr);  // stale: not served as loaded
  EXPECT_EQ(cache_.Find("f"), held);            // but still the cache's until read again

  const core::Result<CacheGetResult> second = cache_.Get(Entry());
  ASSERT_TRUE(second.ok());
  EXPECT_TRUE(second->loaded_now);
  EXPECT_EQ(fake_.calls(), 2);
  EXPECT_EQ(Floats(*second->forecast), 3000U);
  EXPECT_EQ(Floats(*held), 1000U);  // the plan's copy is untouched
  EXPECT_NE(second->forecast->file->inode, held->file->inode);
  // Both are in memory until the plan ends.
  EXPECT_EQ(cache_.bytes_used(), old_bytes + second->forecast->bytes);
  const std::weak_ptr<const CachedForecast> watch = held;
  held.reset();
  EXPECT_TRUE(watch.expired());
  EXPECT_EQ(cache_.bytes_used(), second->forecast->bytes);
}

// Rewritten in place with as many bytes: the same inode and size, only the time is new.
TEST_F(CacheReloadTest, TheSameSizeWithANewModificationTimeIsReadAgain) {
  ASSERT_TRUE(cache_.Get(Entry()).ok());
  const std::optional<core::FileIdentity> before = core::IdentifyFile(path_.string());
  Write(path_, 1000, 'c');
  // The clock's tick may be coarser than this test: name a time an hour on.
  fs::last_write_time(path_, fs::last_write_time(path_) + std::chrono::hours(1));
  const std::optional<core::FileIdentity> after = core::IdentifyFile(path_.string());
  ASSERT_TRUE(before && after);
  ASSERT_EQ(before->inode, after->inode);
  ASSERT_EQ(before->size, after->size);
  ASSERT_NE(before->modified_ns, after->modified_ns);

  const core::Result<CacheGetResult> again = cache_.Get(Entry());
  ASSERT_TRUE(again.ok());
  EXPECT_TRUE(again->loaded_now);
  EXPECT_EQ(fake_.calls(), 2);
  EXPECT_EQ(again->forecast->file, after);
  // Nothing holds the old copy: only the new one counts.
  EXPECT_EQ(cache_.bytes_used(), again->forecast->bytes);
}

// "latest.nc" pointed at the new cycle's file: the link's target changed, so the file did.
TEST_F(CacheReloadTest, ARetargetedSymlinkIsReadAgain) {
  const fs::path second = dir_.path() / "g.nc";
  Write(second, 2000, 'd');
  const fs::path link = dir_.path() / "latest.nc";
  fs::create_symlink(path_, link);
  const auto entry = [&] { return CatalogEntry{"latest", "latest.nc", fs::canonical(link), link}; };
  ASSERT_TRUE(cache_.Get(entry()).ok());
  EXPECT_FALSE(cache_.Get(entry())->loaded_now);

  fs::remove(link);
  fs::create_symlink(second, link);
  EXPECT_EQ(cache_.FindCurrent("latest"), nullptr);
  const core::Result<CacheGetResult> again = cache_.Get(entry());
  ASSERT_TRUE(again.ok());
  EXPECT_TRUE(again->loaded_now);
  EXPECT_EQ(Floats(*again->forecast), 2000U);
}

// A new version that fails to load (truncated, half written) leaves the copy loaded before in
// service, and is not read again at every use; an explicit reload still says why it fails.
TEST_F(CacheReloadTest, ABrokenNewVersionKeepsTheCopyLoadedBefore) {
  const std::shared_ptr<const CachedForecast> before = cache_.Get(Entry())->forecast;
  ASSERT_NE(before, nullptr);
  Write(path_, kBroken, 'x');
  const core::Result<CacheGetResult> served = cache_.Get(Entry());
  ASSERT_TRUE(served.ok()) << served.status().ToString();
  EXPECT_EQ(served->forecast, before);
  EXPECT_EQ(fake_.calls(), 2);
  EXPECT_EQ(cache_.FindCurrent("f"), before);
  EXPECT_EQ(cache_.Get(Entry())->forecast, before);
  EXPECT_EQ(fake_.calls(), 2);  // that version was tried once
  const core::Result<CacheGetResult> reload = cache_.Get(Entry(), /*reload=*/true);
  EXPECT_EQ(reload.status().code(), core::StatusCode::kInvalidArgument);
  // A file deleted: the copy loaded before keeps being served.
  fs::remove(path_);
  EXPECT_EQ(cache_.FindCurrent("f"), before);
  // A good version after the broken one is read.
  Write(path_, 1500, 'y');
  const core::Result<CacheGetResult> fixed = cache_.Get(Entry());
  ASSERT_TRUE(fixed.ok());
  EXPECT_EQ(Floats(*fixed->forecast), 1500U);
}

// A held old copy is memory in use: a reload that cannot fit beside it is refused, naming it,
// and the old entry stays.
TEST(CacheReloadLimitTest, AHeldOldCopyCountsAgainstTheLimit) {
  const test_util::TempDir dir;
  ASSERT_FALSE(dir.path().empty());
  const fs::path path = dir.path() / "f.nc";
  Write(path, 1000, 'a');
  FileSizedLoader fake;
  auto sized = std::make_shared<core::ForecastData>();
  sized->u_mps.assign(1000, 0.5F);
  const std::size_t one =
      core::BytesHeld(core::ForecastGrid(std::shared_ptr<const core::ForecastData>(sized)));
  ForecastCache cache(one + one / 2, fake.loader());
  const CatalogEntry entry{"f", "f.nc", path};
  const core::Result<CacheGetResult> first = cache.Get(entry);
  ASSERT_TRUE(first.ok());
  const std::shared_ptr<const CachedForecast> held = first->forecast;

  Write(dir.path() / "new.part", 1000, 'b');
  fs::rename(dir.path() / "new.part", path);
  // A use gets the copy loaded before; a reload asked for says why it cannot be.
  EXPECT_EQ(cache.Get(entry)->forecast, held);
  const core::Result<CacheGetResult> refused = cache.Get(entry, /*reload=*/true);
  ASSERT_EQ(refused.status().code(), core::StatusCode::kResourceExhausted);
  EXPECT_NE(refused.status().message().find("f (its previous copy)"), std::string::npos)
      << refused.status().message();
  EXPECT_EQ(cache.Find("f"), held);
  EXPECT_EQ(cache.bytes_used(), one);
}

}  // namespace
}  // namespace zermelo::server
