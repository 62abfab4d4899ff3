#include "client/output_files.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "client/exit_codes.h"

namespace zermelo::client {
namespace {

namespace v1 = zermelo::v1;

std::string ReadAll(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

class OutputFilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (std::filesystem::temp_directory_path() / "zermelo_client_XXXXXX");
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string dir_;
};

void AddExport(v1::PlanResult* result, v1::ExportFormat format, const std::string& name,
               const std::string& content) {
  v1::ExportedFile& file = *result->add_exports();
  file.set_format(format);
  file.set_file_name(name);
  file.set_content(content);
}

TEST_F(OutputFilesTest, OneGotoFileGoesWhereTheFlagSays) {
  v1::PlanResult result;
  AddExport(&result, v1::EXPORT_FORMAT_SLOCUM_GOTO, "goto_l10.ma", "one");
  AddExport(&result, v1::EXPORT_FORMAT_GEOJSON, "plan.geojson", "{}");
  OutputFlags outputs;
  outputs.goto_file = dir_ + "/mission.ma";
  outputs.geojson = dir_ + "/route.json";
  const std::vector<std::string> written = WriteExports(result, outputs, std::cout);
  ASSERT_EQ(written.size(), 2U);
  EXPECT_EQ(written[0], dir_ + "/mission.ma");
  EXPECT_EQ(ReadAll(written[0]), "one");
  EXPECT_EQ(ReadAll(dir_ + "/route.json"), "{}");
}

TEST_F(OutputFilesTest, SeveralGotoFilesGoBesideUnderTheServersNames) {
  v1::PlanResult result;
  AddExport(&result, v1::EXPORT_FORMAT_SLOCUM_GOTO, "goto_l10.ma", "first");
  AddExport(&result, v1::EXPORT_FORMAT_SLOCUM_GOTO, "goto_l11.ma", "second");
  AddExport(&result, v1::EXPORT_FORMAT_SLOCUM_GOTO, "goto_l12.ma", "third");
  OutputFlags outputs;
  outputs.goto_file = dir_ + "/goto_l10.ma";
  const std::vector<std::string> written = WriteExports(result, outputs, std::cout);
  ASSERT_EQ(written.size(), 3U);
  EXPECT_EQ(written[1], dir_ + "/goto_l11.ma");
  EXPECT_EQ(ReadAll(dir_ + "/goto_l10.ma"), "first");
  EXPECT_EQ(ReadAll(dir_ + "/goto_l11.ma"), "second");
  EXPECT_EQ(ReadAll(dir_ + "/goto_l12.ma"), "third");
}

TEST_F(OutputFilesTest, DashWritesOneFileOnStandardOutput) {
  v1::PlanResult result;
  AddExport(&result, v1::EXPORT_FORMAT_SLOCUM_GOTO, "goto_l10.ma", "first");
  AddExport(&result, v1::EXPORT_FORMAT_SLOCUM_GOTO, "goto_l11.ma", "second");
  AddExport(&result, v1::EXPORT_FORMAT_CSV, "plan.csv", "lon,lat");
  OutputFlags csv;
  csv.csv = "-";
  EXPECT_TRUE(WritesStandardOutput(csv));
  std::ostringstream out;
  EXPECT_EQ(WriteExports(result, csv, out), std::vector<std::string>{"standard output"});
  EXPECT_EQ(out.str(), "lon,lat");
  // Two goto files cannot share one stream: the error says what to do.
  OutputFlags goto_file;
  goto_file.goto_file = "-";
  std::ostringstream none;
  EXPECT_THROW((void)WriteExports(result, goto_file, none), std::runtime_error);
  EXPECT_EQ(none.str(), "");
  EXPECT_FALSE(WritesStandardOutput(OutputFlags{}));
}

TEST(CheckStandardOutputTest, OneFlagAtMostAndNotWithJson) {
  OutputFlags outputs;
  outputs.goto_file = "-";
  EXPECT_NO_THROW(CheckStandardOutput(outputs, ""));
  EXPECT_THROW(CheckStandardOutput(outputs, "--json"), UsageError);
  outputs.svg = "-";
  EXPECT_THROW(CheckStandardOutput(outputs, ""), UsageError);
  outputs.svg = "map.svg";
  EXPECT_NO_THROW(CheckStandardOutput(outputs, ""));
}

TEST_F(OutputFilesTest, RefusesServerPathsAndReportsMissingOrUnwritableFiles) {
  v1::PlanResult result;
  AddExport(&result, v1::EXPORT_FORMAT_SLOCUM_GOTO, "../goto_l10.ma", "a");
  AddExport(&result, v1::EXPORT_FORMAT_SLOCUM_GOTO, "goto_l11.ma", "b");
  OutputFlags outputs;
  outputs.goto_file = dir_ + "/goto.ma";
  EXPECT_THROW((void)WriteExports(result, outputs, std::cout), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::path(dir_).parent_path() / "goto_l10.ma"));

  OutputFlags svg;
  svg.svg = dir_ + "/map.svg";
  try {
    (void)WriteExports(result, svg, std::cout);
    ADD_FAILURE() << "no error for a missing SVG";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("EXPORT_FORMAT_SVG"), std::string::npos);
  }

  v1::PlanResult one;
  AddExport(&one, v1::EXPORT_FORMAT_CSV, "plan.csv", "x");
  OutputFlags csv;
  csv.csv = dir_ + "/no/such/dir/plan.csv";
  try {
    (void)WriteExports(one, csv, std::cout);
    ADD_FAILURE() << "no error for an unwritable path";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("cannot write " + csv.csv), std::string::npos);
  }
}

}  // namespace
}  // namespace zermelo::client
