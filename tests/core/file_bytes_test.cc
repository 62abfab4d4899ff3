// ReadFileBytes: a forecast file's bytes read once, refused when the file changes while it is
// read. The changes are made from the test hook between the open and the read, so each case is
// deterministic.
#include "core/forecast/file_bytes.h"

#include <array>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

namespace zermelo::core {
namespace {

namespace fs = std::filesystem;

class FileBytesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("zermelo_file_bytes_" + std::to_string(std::random_device{}()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    path_ = (dir_ / "f.nc").string();
    Write(std::string(1000, 'a'));
    SetModified(std::chrono::system_clock::now() - std::chrono::hours(1));
  }
  void TearDown() override { fs::remove_all(dir_); }

  // In place: the same inode, as `>` in a shell does.
  void Write(const std::string& text) const {
    std::ofstream(path_, std::ios::binary | std::ios::in | std::ios::out | std::ios::trunc) << text;
  }
  void SetModified(std::chrono::system_clock::time_point when) const {
    const auto ns =
        std::chrono::duration_cast<std::chrono::nanoseconds>(when.time_since_epoch()).count();
    const timespec time{static_cast<time_t>(ns / 1000000000),
                        static_cast<decltype(timespec::tv_nsec)>(ns % 1000000000)};
    const std::array<timespec, 2> both = {time, time};
    ASSERT_EQ(utimensat(AT_FDCWD, path_.c_str(), both.data(), 0), 0);
  }

  fs::path dir_;
  std::string path_;
};

TEST_F(FileBytesTest, ReadsTheWholeFile) {
  Write("CDF\x01" + std::string(5000, 'x') + "end");
  SetModified(std::chrono::system_clock::now() - std::chrono::hours(1));
  const Result<FileBytes> bytes = ReadFileBytes(path_, "f.nc", 0);
  ASSERT_TRUE(bytes.ok()) << bytes.status().message();
  EXPECT_EQ(bytes->view(), "CDF\x01" + std::string(5000, 'x') + "end");
}

TEST_F(FileBytesTest, MissingDirectoryAndFifoAreNamedErrors) {
  const Result<FileBytes> missing = ReadFileBytes((dir_ / "none.nc").string(), "none.nc", 0);
  EXPECT_EQ(missing.status().code(), StatusCode::kNotFound);
  EXPECT_EQ(missing.status().message(), "none.nc: forecast file not found");

  const Result<FileBytes> directory = ReadFileBytes(dir_.string(), "d.nc", 0);
  EXPECT_EQ(directory.status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(directory.status().message(), "d.nc: is a directory, not a netCDF file");

  // A FIFO with no writer: refused at once, not a hang on open or read.
  const std::string fifo = (dir_ / "fifo.nc").string();
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  const Result<FileBytes> pipe = ReadFileBytes(fifo, "fifo.nc", 0);
  EXPECT_EQ(pipe.status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(pipe.status().message(), "fifo.nc: is not a regular file");
}

TEST_F(FileBytesTest, LargerThanTheBoundIsRefusedBeforeReading) {
  int reads = 0;
  const Result<FileBytes> bytes = ReadFileBytes(path_, "f.nc", 999, [&] { ++reads; });
  EXPECT_EQ(bytes.status().code(), StatusCode::kResourceExhausted);
  EXPECT_NE(bytes.status().message().find("f.nc: the file has 1000 bytes, more than the 999"),
            std::string::npos)
      << bytes.status().message();
  EXPECT_EQ(reads, 0);
  EXPECT_TRUE(ReadFileBytes(path_, "f.nc", 1000).ok());
}

TEST_F(FileBytesTest, TruncatedWhileReadIsUnavailable) {
  const Result<FileBytes> bytes =
      ReadFileBytes(path_, "f.nc", 0, [&] { fs::resize_file(path_, 400); });
  EXPECT_EQ(bytes.status().code(), StatusCode::kUnavailable);
  EXPECT_TRUE(bytes.status().message().starts_with("f.nc: the file changed size while it was read"))
      << bytes.status().message();
}

TEST_F(FileBytesTest, GrownWhileReadIsUnavailable) {
  const Result<FileBytes> bytes = ReadFileBytes(
      path_, "f.nc", 0, [&] { std::ofstream(path_, std::ios::binary | std::ios::app) << "more"; });
  EXPECT_EQ(bytes.status().code(), StatusCode::kUnavailable);
  EXPECT_NE(bytes.status().message().find("changed size (1000 to 1004 bytes)"), std::string::npos)
      << bytes.status().message();
}

TEST_F(FileBytesTest, RewrittenInPlaceWithTheSameSizeIsUnavailable) {
  const Result<FileBytes> bytes =
      ReadFileBytes(path_, "f.nc", 0, [&] { Write(std::string(1000, 'b')); });
  EXPECT_EQ(bytes.status().code(), StatusCode::kUnavailable);
  EXPECT_NE(bytes.status().message().find("f.nc: the file was rewritten while it was read"),
            std::string::npos)
      << bytes.status().message();
}

// A rewrite within one tick of the file clock leaves size and time as they were: a file modified
// just before the read is read again once it has settled, and the second read gets the new bytes.
TEST_F(FileBytesTest, AFileModifiedJustBeforeTheReadIsReadAgainOnceSettled) {
  const auto modified = std::chrono::system_clock::now() + std::chrono::milliseconds(200);
  SetModified(modified);
  int reads = 0;
  const Result<FileBytes> bytes = ReadFileBytes(path_, "f.nc", 0, [&] {
    if (++reads > 1) return;
    Write(std::string(1000, 'b'));
    SetModified(modified);  // the same tick: fstat cannot see the rewrite
  });
  ASSERT_TRUE(bytes.ok()) << bytes.status().message();
  EXPECT_EQ(reads, 2);
  EXPECT_EQ(bytes->view(), std::string(1000, 'b'));
}

// A writer that replaces the file atomically (write, then rename) never disturbs a read: the
// settled re-read goes through the file that was opened, which nobody writes, so a path renamed
// over while it settles still loads its first version whole.
TEST_F(FileBytesTest, AFileRenamedOverWhileItSettlesLoadsTheVersionThatWasOpened) {
  SetModified(std::chrono::system_clock::now() + std::chrono::milliseconds(200));
  const std::string other = (dir_ / "other.nc").string();
  std::ofstream(other, std::ios::binary) << std::string(700, 'c');
  int reads = 0;
  const Result<FileBytes> bytes = ReadFileBytes(path_, "f.nc", 0, [&] {
    if (++reads == 1) fs::rename(other, path_);
  });
  ASSERT_TRUE(bytes.ok()) << bytes.status().message();
  EXPECT_EQ(reads, 2);
  EXPECT_EQ(bytes->view(), std::string(1000, 'a'));
}

}  // namespace
}  // namespace zermelo::core
