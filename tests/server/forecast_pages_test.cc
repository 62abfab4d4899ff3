#include "server/forecast_pages.h"

#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace zermelo::server {
namespace {

std::map<std::string, v1::Forecast> Named(int count) {
  std::map<std::string, v1::Forecast> all;
  for (int k = 0; k < count; ++k) {
    const std::string id = "f" + std::to_string(1000 + k);
    all[id].set_id(id);
  }
  return all;
}

std::vector<std::string> Ids(const v1::ListForecastsResponse& page) {
  std::vector<std::string> ids;
  for (const v1::Forecast& f : page.forecasts()) ids.push_back(f.id());
  return ids;
}

// Following next_page_token visits every id once, in order, whatever the page size.
TEST(ForecastPagesTest, PagesCoverEveryForecastOnceInIdOrder) {
  const std::map<std::string, v1::Forecast> all = Named(23);
  for (const int size : {1, 2, 5, 22, 23, 24}) {
    std::vector<std::string> seen;
    std::string token;
    int pages = 0;
    do {
      v1::ListForecastsResponse page;
      ASSERT_TRUE(FillForecastPage(all, size, token, &page).ok());
      EXPECT_LE(page.forecasts_size(), size);
      for (const std::string& id : Ids(page)) seen.push_back(id);
      token = page.next_page_token();
      ASSERT_LE(++pages, 23) << "pages must end";
    } while (!token.empty());
    std::vector<std::string> expected;
    expected.reserve(all.size());
    for (const auto& [id, forecast] : all) expected.push_back(id);
    EXPECT_EQ(seen, expected) << "page size " << size;
    EXPECT_EQ(pages, (23 + size - 1) / size) << "page size " << size;
  }
}

// A forecast loaded or evicted between pages changes only its own entry: the token names an id,
// not a position, so the rest is neither repeated nor skipped.
TEST(ForecastPagesTest, AChangeBetweenPagesNeitherRepeatsNorSkips) {
  std::map<std::string, v1::Forecast> all = Named(10);
  v1::ListForecastsResponse first;
  ASSERT_TRUE(FillForecastPage(all, 4, "", &first).ok());
  ASSERT_EQ(Ids(first).back(), "f1003");
  all.erase("f1001");              // evicted from a page already read
  all["f1000a"].set_id("f1000a");  // a new file sorting before the token
  v1::ListForecastsResponse second;
  ASSERT_TRUE(FillForecastPage(all, 4, first.next_page_token(), &second).ok());
  EXPECT_EQ(Ids(second), (std::vector<std::string>{"f1004", "f1005", "f1006", "f1007"}));
}

TEST(ForecastPagesTest, SizesAreDefaultedAndCapped) {
  const std::map<std::string, v1::Forecast> all = Named(kMaxForecastPageSize + 5);
  v1::ListForecastsResponse by_default;
  ASSERT_TRUE(FillForecastPage(all, 0, "", &by_default).ok());
  EXPECT_EQ(by_default.forecasts_size(), kDefaultForecastPageSize);
  v1::ListForecastsResponse capped;
  ASSERT_TRUE(FillForecastPage(all, kMaxForecastPageSize * 10, "", &capped).ok());
  EXPECT_EQ(capped.forecasts_size(), kMaxForecastPageSize);
  EXPECT_FALSE(capped.next_page_token().empty());
}

TEST(ForecastPagesTest, BadSizesAndTokensAreRefusedNamingTheField) {
  const std::map<std::string, v1::Forecast> all = Named(3);
  v1::ListForecastsResponse page;
  const core::Status negative = FillForecastPage(all, -1, "", &page);
  EXPECT_EQ(negative.code(), core::StatusCode::kInvalidArgument);
  EXPECT_EQ(negative.message().rfind("page_size: ", 0), 0U) << negative.message();
  EXPECT_NE(negative.message().find("got -1"), std::string::npos) << negative.message();
  // Not hex, odd length, an empty id, and control characters once decoded.
  for (const std::string token : {"zz", "abc", "0a"}) {
    const core::Status bad = FillForecastPage(all, 1, token, &page);
    EXPECT_EQ(bad.code(), core::StatusCode::kInvalidArgument) << token;
    EXPECT_EQ(bad.message().rfind("page_token: ", 0), 0U) << bad.message();
  }
  // A token of an id the list no longer holds is still good: the page starts after it.
  v1::ListForecastsResponse after;
  ASSERT_TRUE(FillForecastPage(all, 5, ForecastPageToken("f1000a"), &after).ok());
  EXPECT_EQ(Ids(after), (std::vector<std::string>{"f1001", "f1002"}));
  EXPECT_TRUE(after.next_page_token().empty());
}

}  // namespace
}  // namespace zermelo::server
