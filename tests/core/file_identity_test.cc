#include "core/forecast/file_identity.h"

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <gtest/gtest.h>

namespace zermelo::core {
namespace {

namespace fs = std::filesystem;

class FileIdentityTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("zermelo_identity_" + std::to_string(std::random_device{}()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    path_ = (dir_ / "f.nc").string();
    std::ofstream(path_) << std::string(1000, 'a');
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path dir_;
  std::string path_;
};

TEST_F(FileIdentityTest, AnUntouchedFileIsUnchanged) {
  const std::optional<FileIdentity> before = IdentifyFile(path_);
  ASSERT_TRUE(before.has_value());
  EXPECT_EQ(before->size, 1000);
  const WatchedFile watched(path_);
  ASSERT_TRUE(watched.is_open());
  EXPECT_TRUE(watched.CheckUnchanged("f.nc").ok());
}

TEST_F(FileIdentityTest, TruncationIsSeenAndNamed) {
  const WatchedFile watched(path_);
  fs::resize_file(path_, 900);
  const Status s = watched.CheckUnchanged("f.nc");
  EXPECT_EQ(s.code(), StatusCode::kUnavailable);
  EXPECT_EQ(s.message(),
            "f.nc: the file changed size (1000 to 900 bytes) while it was read: try again when "
            "it is written");
}

TEST_F(FileIdentityTest, ARewriteOfTheSameSizeIsSeen) {
  const WatchedFile watched(path_);
  // Set the modification time explicitly: two writes within one clock tick could share one.
  std::ofstream(path_, std::ios::in | std::ios::out) << 'b';
  fs::last_write_time(path_, fs::last_write_time(path_) + std::chrono::seconds(1));
  const Status s = watched.CheckUnchanged("f.nc");
  EXPECT_EQ(s.code(), StatusCode::kUnavailable);
  EXPECT_NE(s.message().find("was rewritten"), std::string::npos) << s.message();
}

TEST_F(FileIdentityTest, ARenameOverThePathOrARemovalLeavesWhatWasReadWhole) {
  // The reader's open file is the old inode, which a rename or an unlink does not change.
  const FileIdentity before = *IdentifyFile(path_);
  const WatchedFile watched(path_);
  const std::string other = (dir_ / "g.nc").string();
  std::ofstream(other) << std::string(500, 'b');
  fs::rename(other, path_);
  EXPECT_TRUE(watched.CheckUnchanged("f.nc").ok());
  EXPECT_NE(IdentifyFile(path_)->inode, before.inode);
  fs::remove(path_);
  EXPECT_TRUE(watched.CheckUnchanged("f.nc").ok());
  EXPECT_FALSE(IdentifyFile(path_).has_value());
}

}  // namespace
}  // namespace zermelo::core
