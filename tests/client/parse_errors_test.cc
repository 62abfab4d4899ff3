// CLI11's errors as the client's one line, with the nearest name for a typo.
#include "client/parse_errors.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace zermelo::client {
namespace {

const std::vector<std::string> kFlags = {"--forecast", "--start", "--goal", "--speed", "-o"};

TEST(NearestNameTest, OneOrTwoEditsFindTheFlag) {
  EXPECT_EQ(NearestName("--forcast", kFlags), "--forecast");    // a deletion
  EXPECT_EQ(NearestName("--forecasts", kFlags), "--forecast");  // an insertion
  EXPECT_EQ(NearestName("--sped", kFlags), "--speed");
  EXPECT_EQ(NearestName("--gaol", kFlags), "--goal");  // two letters swapped: one edit
  EXPECT_EQ(NearestName("--strat", kFlags), "--start");
}

TEST(NearestNameTest, NothingCloseSuggestsNothing) {
  EXPECT_EQ(NearestName("--verbose", kFlags), std::nullopt);
  EXPECT_EQ(NearestName("--forecast", kFlags), std::nullopt);  // not a typo: the name itself
  EXPECT_EQ(NearestName("-x", kFlags), std::nullopt);  // one edit of two characters is a guess
  EXPECT_EQ(NearestName("--goal", {}), std::nullopt);
}

class ParseErrorLineTest : public ::testing::Test {
 protected:
  ParseErrorLineTest() {
    app_.require_subcommand(1);
    app_.add_option("--server", server_);
    plan_ = app_.add_subcommand("plan", "plan");
    plan_->add_option("--forecast", forecast_);
    plan_->add_option("--start", start_)->required();
    plan_->add_option("--sectors", sectors_)->check(CLI::Range(1, 3));
    app_.add_subcommand("health", "health");
  }
  // The line for `args`, which must fail to parse.
  std::string LineFor(std::vector<std::string> args) {
    std::vector<std::string> reversed(args.rbegin(), args.rend());
    try {
      app_.parse(reversed);
    } catch (const CLI::ParseError& error) {
      return ParseErrorLine(app_, error);
    }
    ADD_FAILURE() << "parsed";
    return "";
  }

  CLI::App app_{"test", "zermelo"};
  CLI::App* plan_ = nullptr;
  std::string server_;
  std::string forecast_;
  std::string start_;
  int sectors_ = 0;
};

TEST_F(ParseErrorLineTest, AMistypedFlagNamesTheNearestOne) {
  EXPECT_EQ(LineFor({"plan", "--start", "0,0", "--forcast", "jet"}),
            "zermelo: plan: unknown flag --forcast (did you mean --forecast?)");
  EXPECT_EQ(LineFor({"plan", "--start", "0,0", "--forcast=jet"}),
            "zermelo: plan: unknown flag --forcast (did you mean --forecast?)");
  EXPECT_EQ(LineFor({"plan", "--start", "0,0", "--verbose"}),
            "zermelo: plan: unknown flag --verbose");
}

TEST_F(ParseErrorLineTest, AMistypedCommandNamesTheNearestOne) {
  EXPECT_EQ(LineFor({"plann"}), "zermelo: unknown command 'plann' (did you mean plan?)");
  EXPECT_EQ(LineFor({"--sever", "x", "plan", "--start", "0,0"}),
            "zermelo: unknown flag --sever (did you mean --server?)");
}

TEST_F(ParseErrorLineTest, CliElevensOwnChecksAreOneLineNamingTheCommand) {
  const std::string required = LineFor({"plan"});
  EXPECT_EQ(required, "zermelo: plan: --start is required");
  const std::string range = LineFor({"plan", "--start", "0,0", "--sectors", "4"});
  EXPECT_EQ(range.rfind("zermelo: plan: --sectors", 0), 0U) << range;
  EXPECT_EQ(range.find('\n'), std::string::npos);
  EXPECT_EQ(LineFor({}), "zermelo: give a command: plan, health (see zermelo --help)");
}

}  // namespace
}  // namespace zermelo::client
