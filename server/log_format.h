// The server's log lines: text or JSON, timestamps in UTC, and per-line fields (method, request
// id, code, ...) that a call attaches to the lines it logs.
//
// Text:  2026-12-17T11:55:39.123Z info rpc method=PlanMission request_id=3f2a... code=OK ...
// JSON:  {"time":"2026-12-17T11:55:39.123Z","level":"info","message":"rpc","method":...}
// Both carry the same fields. A JSON line is one object, printable ASCII, that parses whatever
// the message or a field holds (quotes, newlines, control characters, invalid UTF-8: replaced by
// U+FFFD). The text format leaves the message as given (callers escape outside input with
// core::EscapeText) and escapes field values.
//
// Fields are thread-local: ScopedLogFields attaches them to every line logged on its thread
// while it lives, so lines logged deep inside a call's work (a forecast load, HDF5's diagnostics)
// carry the call's request id too. That needs a synchronous logger (the default).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <spdlog/formatter.h>
#include <spdlog/logger.h>

namespace zermelo::server {

enum class LogFormat { kText, kJson };

// "text" or "json"; nullopt for anything else.
std::optional<LogFormat> ParseLogFormat(std::string_view name);

// One key and value a line carries besides its message. A number is a JSON number and, in text,
// `text` (already formatted).
struct LogField {
  std::string key;
  std::string text;
  std::optional<double> number;

  static LogField Text(std::string key, std::string value);
  // `value` rounded to `decimals` places in both formats.
  static LogField Number(std::string key, double value, int decimals);
};

// Attaches `fields` to the lines logged on this thread until destroyed. Scopes nest; a key set by
// an inner scope hides the outer one's. Destroy in reverse order of construction (automatic
// variables do).
class ScopedLogFields {
 public:
  explicit ScopedLogFields(std::vector<LogField> fields);
  ~ScopedLogFields();
  ScopedLogFields(const ScopedLogFields&) = delete;
  ScopedLogFields& operator=(const ScopedLogFields&) = delete;
  ScopedLogFields(ScopedLogFields&&) = delete;
  ScopedLogFields& operator=(ScopedLogFields&&) = delete;

 private:
  friend std::vector<const LogField*> CurrentLogFields();
  std::vector<LogField> fields_;
  const ScopedLogFields* outer_;
};

// The fields attached on this thread: outermost scope first, each key once (the innermost).
std::vector<const LogField*> CurrentLogFields();

// " key=value" for each current field: the value escaped (core::EscapeText), in double quotes
// (with '"' as \") when it is empty or holds a space, '"' or '='.
void AppendTextFields(std::string& out);

// A formatter for spdlog sinks. Text colours the level (for a colour sink on a terminal); JSON
// never does, so that a colour sink cannot put escape codes into it.
std::unique_ptr<spdlog::formatter> MakeLogFormatter(LogFormat format);

// A logger named `name` writing to stderr in `format`: text in colour on a terminal, JSON never.
std::shared_ptr<spdlog::logger> MakeStderrLogger(const std::string& name, LogFormat format);

// Routes gRPC's own log lines (gpr_log) through spdlog, so they take the same format. Messages
// are escaped: gRPC quotes peers' bytes in them.
void RouteGrpcLogsToSpdlog();

}  // namespace zermelo::server
