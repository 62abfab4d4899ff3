// Text from the server reaches the terminal escaped and on one line: a forecast id, reason,
// warning, progress detail or status message with ESC, BEL or a newline in it.
#include "client/shown_text.h"

#include <algorithm>
#include <string>

#include <grpcpp/support/status.h>
#include <gtest/gtest.h>

#include "client/exit_codes.h"
#include "client/forecast_text.h"
#include "client/plan_table.h"
#include "client/progress_bar.h"
#include "client/text_table.h"

namespace zermelo::client {
namespace {

namespace v1 = zermelo::v1;

// A terminal title change, a screen clear and a forged line.
const std::string kHostile = "x\x1b]0;owned\x07\x1b[2J\nforged: line\r";
const std::string kEscaped = R"(x\x1b]0;owned\x07\x1b[2J\nforged: line\r)";

// No control character but the line ends, and no C1 control (UTF-8 C2 80..C2 9F).
bool Printable(const std::string& text) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto byte = static_cast<unsigned char>(text[i]);
    if ((byte < 0x20 && byte != '\n') || byte == 0x7f) return false;
    if (byte == 0xc2 && i + 1 < text.size() && static_cast<unsigned char>(text[i + 1]) < 0xa0) {
      return false;
    }
  }
  return true;
}

int Lines(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

TEST(ShownTextTest, EscapesControlsAndKeepsUtf8) {
  EXPECT_EQ(Shown(kHostile), kEscaped);
  EXPECT_EQ(Shown("Île d'Ouessant, 0.3 m/s"), "Île d'Ouessant, 0.3 m/s");
  EXPECT_EQ(Shown("csi \xc2\x9b"
                  "31m"),
            "csi \\xc2\\x9b31m");
  EXPECT_LT(Shown(std::string(100000, 'a')).size(), 2 * kShownBytes);
}

TEST(ShownTextTest, ATableCellCannotSplitItsRow) {
  const std::string table = FormatTable({"id", "kind"}, {{kHostile, "file"}, {"jet", "ANALYTIC"}});
  EXPECT_EQ(Lines(table), 4) << table;  // header, rule, two rows
  EXPECT_TRUE(Printable(table)) << table;
  EXPECT_NE(table.find(kEscaped), std::string::npos) << table;
}

TEST(ShownTextTest, ForecastListAndLoadResult) {
  v1::ListForecastsResponse list;
  list.add_forecasts()->set_id(kHostile);
  const std::string listed = FormatForecastList(list);
  EXPECT_EQ(Lines(listed), 4) << listed;  // header, rule, one row, the cache line
  EXPECT_TRUE(Printable(listed)) << listed;

  v1::LoadForecastResponse load;
  load.mutable_forecast()->set_id(kHostile);
  load.mutable_forecast()->set_description(kHostile);
  load.add_evicted(kHostile);
  const std::string loaded = FormatLoadResult(load);
  EXPECT_EQ(Lines(loaded), 2) << loaded;  // "loaded ..." and "evicted: ..."
  EXPECT_TRUE(Printable(loaded)) << loaded;
}

TEST(ShownTextTest, ReasonsWarningsSamplesAndProgress) {
  v1::PlanResult unreachable;
  unreachable.set_outcome(v1::OUTCOME_UNREACHABLE);
  unreachable.set_reason(kHostile);
  unreachable.mutable_plan()->add_warnings(kHostile);
  const std::string text = FormatPlanResult(unreachable);
  EXPECT_EQ(Lines(text), 2) << text;  // "unreachable: ..." and "warning: ..."
  EXPECT_TRUE(Printable(text)) << text;

  v1::DepartureSample sample;
  sample.set_excluded_reason(kHostile);
  EXPECT_TRUE(Printable(FormatDepartureSample(sample, {})));
  EXPECT_EQ(Lines(FormatDepartureSample(sample, {})), 0);

  v1::Progress progress;
  progress.set_detail(kHostile);
  EXPECT_TRUE(Printable(FormatProgress(progress)));
  EXPECT_EQ(Lines(FormatProgress(progress)), 0);
}

TEST(ShownTextTest, AStatusMessageIsOneLine) {
  const std::string line = FormatRpcError(
      "plan", grpc::Status(grpc::StatusCode::INVALID_ARGUMENT, kHostile), "127.0.0.1:50051");
  EXPECT_EQ(Lines(line), 0) << line;
  EXPECT_TRUE(Printable(line)) << line;
  EXPECT_NE(line.find(kEscaped), std::string::npos) << line;
}

}  // namespace
}  // namespace zermelo::client
