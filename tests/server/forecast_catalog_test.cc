#include "server/forecast_catalog.h"

#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include "tests/server/temp_dir.h"

namespace zermelo::server {
namespace {

namespace fs = std::filesystem;
using core::StatusCode;
using test_util::TempDir;

std::vector<std::string> Ids(const std::vector<CatalogEntry>& entries) {
  std::vector<std::string> ids;
  ids.reserve(entries.size());
  for (const CatalogEntry& entry : entries) ids.push_back(entry.id);
  return ids;
}

TEST(ForecastCatalogTest, ScanRefusesMissingDirectoryAndPlainFile) {
  const TempDir dir;
  ASSERT_FALSE(dir.path().empty());
  const core::Result<ForecastCatalog> missing = ForecastCatalog::Scan(dir.path() / "nope");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.status().code(), StatusCode::kNotFound);
  EXPECT_NE(missing.status().message().find("forecast_dir"), std::string::npos);
  EXPECT_NE(missing.status().message().find("does not exist"), std::string::npos);

  const fs::path file = dir.Write("plain.nc", "x");
  const core::Result<ForecastCatalog> plain = ForecastCatalog::Scan(file);
  ASSERT_FALSE(plain.ok());
  EXPECT_EQ(plain.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(plain.status().message().find("forecast_dir"), std::string::npos);
  EXPECT_NE(plain.status().message().find("not a directory"), std::string::npos);
}

TEST(ForecastCatalogTest, ListsRegularNcFilesById) {
  const TempDir dir;
  ASSERT_FALSE(dir.path().empty());
  dir.Write("b_model.nc", "x");
  dir.Write("a_model.nc", "x");
  dir.Write("notes.txt", "x");
  dir.Write(".hidden.nc", "x");
  dir.Write("half.nc.tmp", "x");
  fs::create_directory(dir.path() / "folder.nc");
  const core::Result<ForecastCatalog> catalog = ForecastCatalog::Scan(dir.path());
  ASSERT_TRUE(catalog.ok()) << catalog.status().ToString();
  EXPECT_TRUE(catalog->configured());
  const std::vector<CatalogEntry> entries = catalog->List();
  EXPECT_EQ(Ids(entries), (std::vector<std::string>{"a_model", "b_model"}));
  ASSERT_EQ(entries.size(), 2U);
  EXPECT_EQ(entries[0].file_name, "a_model.nc");
  EXPECT_EQ(entries[0].path, fs::canonical(dir.path() / "a_model.nc"));
}

TEST(ForecastCatalogTest, ResolvesIdOrFileName) {
  const TempDir dir;
  ASSERT_FALSE(dir.path().empty());
  dir.Write("wa_RTOFS_global.nc", "x");
  const core::Result<ForecastCatalog> catalog = ForecastCatalog::Scan(dir.path());
  ASSERT_TRUE(catalog.ok());
  for (const char* name : {"wa_RTOFS_global", "wa_RTOFS_global.nc"}) {
    const core::Result<CatalogEntry> entry = catalog->Resolve(name, "id");
    ASSERT_TRUE(entry.ok()) << name << ": " << entry.status().ToString();
    EXPECT_EQ(entry->id, "wa_RTOFS_global");
    EXPECT_EQ(entry->file_name, "wa_RTOFS_global.nc");
    EXPECT_EQ(entry->path, fs::canonical(dir.path() / "wa_RTOFS_global.nc"));
  }
}

TEST(ForecastCatalogTest, RefusesNamesThatAreNotPlainFileNames) {
  const TempDir dir;
  ASSERT_FALSE(dir.path().empty());
  dir.Write("ok.nc", "x");
  const core::Result<ForecastCatalog> catalog = ForecastCatalog::Scan(dir.path());
  ASSERT_TRUE(catalog.ok());
  const std::vector<std::string> bad = {
      "",  "../ok", "sub/ok.nc", "/etc/passwd",        "..\\ok", std::string("ok\0.nc", 6),
      ".", "..",    ".ok",       std::string(256, 'a')};
  for (const std::string& name : bad) {
    const core::Result<CatalogEntry> entry = catalog->Resolve(name, "mission.forecast_id");
    ASSERT_FALSE(entry.ok()) << "'" << name << "' was accepted";
    EXPECT_EQ(entry.status().code(), StatusCode::kInvalidArgument) << name;
    EXPECT_EQ(entry.status().message().rfind("mission.forecast_id: ", 0), 0U)
        << entry.status().message();
  }
}

TEST(ForecastCatalogTest, UnknownNameIsNotFound) {
  const TempDir dir;
  ASSERT_FALSE(dir.path().empty());
  const core::Result<ForecastCatalog> catalog = ForecastCatalog::Scan(dir.path());
  ASSERT_TRUE(catalog.ok());
  const core::Result<CatalogEntry> entry = catalog->Resolve("x", "id");
  ASSERT_FALSE(entry.ok());
  EXPECT_EQ(entry.status().code(), StatusCode::kNotFound);
  EXPECT_EQ(entry.status().message(), "id: no forecast 'x' in the forecast directory");
}

TEST(ForecastCatalogTest, FindsFilesAddedAfterScanAndForgetsRemovedOnes) {
  const TempDir dir;
  ASSERT_FALSE(dir.path().empty());
  const core::Result<ForecastCatalog> catalog = ForecastCatalog::Scan(dir.path());
  ASSERT_TRUE(catalog.ok());
  EXPECT_TRUE(catalog->List().empty());
  const fs::path file = dir.Write("late.nc", "x");
  EXPECT_TRUE(catalog->Resolve("late", "id").ok());
  EXPECT_EQ(Ids(catalog->List()), std::vector<std::string>{"late"});
  fs::remove(file);
  EXPECT_EQ(catalog->Resolve("late", "id").status().code(), StatusCode::kNotFound);
  EXPECT_TRUE(catalog->List().empty());
}

TEST(ForecastCatalogTest, RefusesSymlinkPointingOutOfTheDirectory) {
  const TempDir outside;
  const TempDir dir;
  ASSERT_FALSE(outside.path().empty());
  ASSERT_FALSE(dir.path().empty());
  const fs::path secret = outside.Write("secret.nc", "x");
  const fs::path inner = dir.Write("inner.nc", "x");
  std::error_code error;
  fs::create_symlink(secret, dir.path() / "escape.nc", error);
  ASSERT_FALSE(error) << error.message();
  fs::create_symlink(inner, dir.path() / "alias.nc", error);
  ASSERT_FALSE(error) << error.message();

  const core::Result<ForecastCatalog> catalog = ForecastCatalog::Scan(dir.path());
  ASSERT_TRUE(catalog.ok());
  const core::Result<CatalogEntry> escape = catalog->Resolve("escape", "id");
  ASSERT_FALSE(escape.ok());
  EXPECT_EQ(escape.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(escape.status().message().find("outside the forecast directory"), std::string::npos);
  // A link to a file inside is fine, and resolves to that file.
  const core::Result<CatalogEntry> alias = catalog->Resolve("alias", "id");
  ASSERT_TRUE(alias.ok()) << alias.status().ToString();
  EXPECT_EQ(alias->path, fs::canonical(inner));
  EXPECT_EQ(Ids(catalog->List()), (std::vector<std::string>{"alias", "inner"}));
}

// One file name that is not UTF-8 made ListForecasts fail for every client (protobuf refuses
// the string): it is skipped, logged once (escaped), and the others are listed.
TEST(ForecastCatalogTest, SkipsNamesThatAreNotUtf8WithOneEscapedLogLine) {
  const TempDir dir;
  ASSERT_FALSE(dir.path().empty());
  dir.Write("good.nc", "x");
  dir.Write("bad\xff\n.nc", "x");
  std::ostringstream log;
  const auto previous = spdlog::default_logger();
  spdlog::set_default_logger(std::make_shared<spdlog::logger>(
      "test", std::make_shared<spdlog::sinks::ostream_sink_st>(log)));
  const core::Result<ForecastCatalog> catalog = ForecastCatalog::Scan(dir.path());
  ASSERT_TRUE(catalog.ok()) << catalog.status().ToString();
  const std::vector<std::string> first = Ids(catalog->List());
  // The service holds its own copy of the catalog: the copy must share the names already logged.
  const ForecastCatalog copy = *catalog;  // NOLINT(performance-unnecessary-copy-initialization)
  const std::vector<std::string> second = Ids(copy.List());
  spdlog::set_default_logger(previous);
  EXPECT_EQ(first, std::vector<std::string>{"good"});
  EXPECT_EQ(second, std::vector<std::string>{"good"});
  const std::string text = log.str();
  EXPECT_NE(text.find("skipping 'bad\\xff\\n.nc': its name is not valid UTF-8"), std::string::npos)
      << text;
  EXPECT_EQ(text.find('\n'), text.rfind('\n')) << "more than one line:\n" << text;
  const core::Status refused = catalog->Resolve("bad\xff", "id").status();
  EXPECT_EQ(refused.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(refused.message(), "id: forecast 'bad\\xff' is not valid UTF-8");
}

TEST(ForecastCatalogTest, EmptyCatalogHasNothing) {
  const ForecastCatalog catalog;
  EXPECT_FALSE(catalog.configured());
  EXPECT_TRUE(catalog.List().empty());
  const core::Result<CatalogEntry> entry = catalog.Resolve("x", "id");
  ASSERT_FALSE(entry.ok());
  EXPECT_EQ(entry.status().code(), StatusCode::kNotFound);
  // Still refuses a path before saying it is not found.
  EXPECT_EQ(catalog.Resolve("../x", "id").status().code(), StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace zermelo::server
