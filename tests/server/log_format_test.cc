// The server's log formats: a JSON line parses (strictly, by nlohmann::json) whatever the message
// and fields hold, both formats stamp UTC with a Z, and call fields reach both.
#include "server/log_format.h"

#include <chrono>
#include <memory>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <spdlog/details/log_msg.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

namespace zermelo::server {
namespace {

// 2024-10-29T12:34:56.789Z: 1730205296 s after the epoch (date -u -d @1730205296).
const spdlog::log_clock::time_point kTime =
    spdlog::log_clock::time_point(std::chrono::milliseconds(1730205296789LL));

std::string Format(LogFormat format, std::string_view message,
                   spdlog::level::level_enum level = spdlog::level::info) {
  const spdlog::details::log_msg msg(kTime, spdlog::source_loc{}, "test", level,
                                     spdlog::string_view_t(message.data(), message.size()));
  spdlog::memory_buf_t out;
  MakeLogFormatter(format)->format(msg, out);
  return {out.data(), out.size()};
}

// Lines a real logger writes in `format`, one per message.
std::vector<std::string> LoggedLines(LogFormat format, const std::vector<std::string>& messages) {
  std::ostringstream stream;
  auto sink = std::make_shared<spdlog::sinks::ostream_sink_mt>(stream);
  spdlog::logger logger("test", sink);
  logger.set_formatter(MakeLogFormatter(format));
  for (const std::string& message : messages) logger.warn("{}", message);
  std::vector<std::string> lines;
  std::istringstream in(stream.str());
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

const std::string kHostile =
    "say \"hi\"\nforged {\"level\":\"info\"}\t\x01\x1b[31m \xff\xfe bad \xc3 cut \\ end";
const std::regex kUtcTime(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d\.\d{3}Z)");

TEST(LogFormatTest, ParsesItsNames) {
  EXPECT_EQ(ParseLogFormat("text"), LogFormat::kText);
  EXPECT_EQ(ParseLogFormat("json"), LogFormat::kJson);
  EXPECT_FALSE(ParseLogFormat("JSON").has_value());
  EXPECT_FALSE(ParseLogFormat("").has_value());
}

TEST(LogFormatTest, JsonLineIsOneObjectWithUtcTime) {
  const std::string line = Format(LogFormat::kJson, "serving");
  ASSERT_FALSE(line.empty());
  EXPECT_EQ(line.back(), '\n');
  EXPECT_EQ(line.find('\n'), line.size() - 1);
  const nlohmann::json parsed = nlohmann::json::parse(line);
  EXPECT_EQ(parsed["time"], "2024-10-29T12:34:56.789Z");
  EXPECT_EQ(parsed["level"], "info");
  EXPECT_EQ(parsed["message"], "serving");
  EXPECT_EQ(parsed.size(), 3U);
}

TEST(LogFormatTest, TextLineHasUtcTimeAndLevel) {
  EXPECT_EQ(Format(LogFormat::kText, "serving", spdlog::level::err),
            "2024-10-29T12:34:56.789Z error serving\n");
}

TEST(LogFormatTest, EveryJsonLineParsesWhateverItHolds) {
  const ScopedLogFields fields({LogField::Text("request_id", "r\"1\n"),
                                LogField::Text("error", kHostile),
                                LogField::Number("duration_ms", 12.345, 1)});
  const std::vector<std::string> messages = {
      kHostile, "", "\"", "\\", std::string(1, '\0'), "\xe2\x82", "plain", "caf\xc3\xa9 \xc2\x9b"};
  const std::vector<std::string> lines = LoggedLines(LogFormat::kJson, messages);
  ASSERT_EQ(lines.size(), messages.size());
  for (const std::string& line : lines) {
    nlohmann::json parsed;
    ASSERT_NO_THROW(parsed = nlohmann::json::parse(line)) << line;
    ASSERT_TRUE(parsed.is_object()) << line;
    EXPECT_TRUE(std::regex_match(parsed["time"].get<std::string>(), kUtcTime)) << line;
    EXPECT_EQ(parsed["level"], "warning");
    EXPECT_EQ(parsed["request_id"], "r\"1\n");  // escaped for JSON, and back
    EXPECT_TRUE(parsed["duration_ms"].is_number()) << line;
    EXPECT_DOUBLE_EQ(parsed["duration_ms"].get<double>(), 12.3);
    // Printable ASCII only: no raw control byte, nothing for a terminal to act on.
    for (const char c : line) {
      EXPECT_TRUE(c >= 0x20 && c <= 0x7E) << "byte " << static_cast<int>(c) << " in " << line;
    }
  }
  // Valid UTF-8 survives; bytes that are not UTF-8 become U+FFFD.
  EXPECT_EQ(nlohmann::json::parse(lines[7])["message"], "caf\xc3\xa9 \xc2\x9b");
  const std::string hostile = nlohmann::json::parse(lines[0])["message"];
  EXPECT_NE(hostile.find("say \"hi\"\nforged"), std::string::npos) << hostile;
  EXPECT_NE(hostile.find("\xef\xbf\xbd"), std::string::npos) << hostile;
}

TEST(LogFormatTest, TextFieldsAreEscapedOnOneLine) {
  const ScopedLogFields fields({LogField::Text("method", "PlanMission"),
                                LogField::Text("error", "x\nrpc method=Forged \"q\""),
                                LogField::Number("duration_ms", 3.0, 1)});
  const std::string line = Format(LogFormat::kText, "rpc");
  EXPECT_EQ(line,
            "2024-10-29T12:34:56.789Z info rpc method=PlanMission "
            "error=\"x\\nrpc method=Forged \\\"q\\\"\" duration_ms=3.0\n");
}

TEST(LogFormatTest, InnerFieldsHideOuterOnes) {
  const ScopedLogFields outer(
      {LogField::Text("method", "Outer"), LogField::Text("request_id", "a")});
  {
    const ScopedLogFields inner({LogField::Text("method", "Inner"), LogField::Text("code", "OK")});
    std::string text;
    AppendTextFields(text);
    EXPECT_EQ(text, " request_id=a method=Inner code=OK");
    const nlohmann::json parsed = nlohmann::json::parse(Format(LogFormat::kJson, "m"));
    EXPECT_EQ(parsed["method"], "Inner");
    EXPECT_EQ(parsed.size(), 6U);  // time, level, message, request_id, method, code
  }
  std::string text;
  AppendTextFields(text);
  EXPECT_EQ(text, " method=Outer request_id=a");
}

// A field cannot replace the line's own keys.
TEST(LogFormatTest, FieldsCannotOverwriteTimeLevelOrMessage) {
  const ScopedLogFields fields({LogField::Text("time", "forged"), LogField::Text("message", "x")});
  const nlohmann::json parsed = nlohmann::json::parse(Format(LogFormat::kJson, "real"));
  EXPECT_EQ(parsed["time"], "2024-10-29T12:34:56.789Z");
  EXPECT_EQ(parsed["message"], "real");
}

}  // namespace
}  // namespace zermelo::server
