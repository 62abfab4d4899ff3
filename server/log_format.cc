#include "server/log_format.h"

#include <chrono>
#include <cmath>
#include <ctime>
#include <unordered_set>
#include <utility>

#include <grpc/support/log.h>
#include <nlohmann/json.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

#include "core/common/safe_text.h"

namespace zermelo::server {
namespace {

// A field value longer than this is cut (a status message is far shorter; this bounds the rest).
constexpr std::size_t kMaxFieldBytes = 4096;

thread_local const ScopedLogFields* innermost_fields = nullptr;

// "2026-12-17T11:55:39.123Z".
std::string UtcTime(spdlog::log_clock::time_point time) {
  const auto seconds = std::chrono::floor<std::chrono::seconds>(time);
  const auto millis = std::chrono::duration_cast<std::chrono::milliseconds>(time - seconds).count();
  const std::time_t t = std::chrono::system_clock::to_time_t(seconds);
  std::tm tm{};
  gmtime_r(&t, &tm);
  return fmt::format("{:04}-{:02}-{:02}T{:02}:{:02}:{:02}.{:03}Z", tm.tm_year + 1900, tm.tm_mon + 1,
                     tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec, millis);
}

void Append(spdlog::memory_buf_t& dest, std::string_view text) {
  dest.append(text.data(), text.data() + text.size());
}

std::string_view LevelName(spdlog::level::level_enum level) {
  const spdlog::string_view_t name = spdlog::level::to_string_view(level);
  return {name.data(), name.size()};
}

// Cut at kMaxFieldBytes, saying how much was left out (as core::EscapeText does).
std::string Cut(const std::string& value) {
  if (value.size() <= kMaxFieldBytes) return value;
  return value.substr(0, kMaxFieldBytes) + "...(" + std::to_string(value.size() - kMaxFieldBytes) +
         " more bytes)";
}

class LineFormatter final : public spdlog::formatter {
 public:
  explicit LineFormatter(LogFormat format) : format_(format) {}

  void format(const spdlog::details::log_msg& msg, spdlog::memory_buf_t& dest) override {
    if (format_ == LogFormat::kJson) {
      FormatJson(msg, dest);
    } else {
      FormatText(msg, dest);
    }
  }

  std::unique_ptr<spdlog::formatter> clone() const override {
    return std::make_unique<LineFormatter>(format_);
  }

 private:
  static void FormatText(const spdlog::details::log_msg& msg, spdlog::memory_buf_t& dest) {
    Append(dest, UtcTime(msg.time));
    Append(dest, " ");
    msg.color_range_start = dest.size();
    Append(dest, LevelName(msg.level));
    msg.color_range_end = dest.size();
    Append(dest, " ");
    Append(dest, std::string_view(msg.payload.data(), msg.payload.size()));
    std::string fields;
    AppendTextFields(fields);
    Append(dest, fields);
    Append(dest, "\n");
  }

  static void FormatJson(const spdlog::details::log_msg& msg, spdlog::memory_buf_t& dest) {
    nlohmann::ordered_json line;
    line["time"] = UtcTime(msg.time);
    line["level"] = LevelName(msg.level);
    line["message"] = std::string(msg.payload.data(), msg.payload.size());
    for (const LogField* field : CurrentLogFields()) {
      if (field->key == "time" || field->key == "level" || field->key == "message") continue;
      if (field->number && std::isfinite(*field->number)) {
        line[field->key] = *field->number;
      } else {
        line[field->key] = Cut(field->text);
      }
    }
    // ensure_ascii: every byte past ASCII as \u escapes (C1 controls included), and `replace`
    // turns bytes that are not UTF-8 into U+FFFD instead of throwing.
    Append(dest,
           line.dump(-1, ' ', /*ensure_ascii=*/true, nlohmann::json::error_handler_t::replace));
    Append(dest, "\n");
  }

  LogFormat format_;
};

void LogFromGrpc(gpr_log_func_args* args) {
  spdlog::level::level_enum level = spdlog::level::err;
  if (args->severity == GPR_LOG_SEVERITY_DEBUG) level = spdlog::level::debug;
  if (args->severity == GPR_LOG_SEVERITY_INFO) level = spdlog::level::info;
  spdlog::log(level, "grpc {}:{}: {}", core::EscapeText(args->file != nullptr ? args->file : ""),
              args->line,
              core::EscapeText(args->message != nullptr ? args->message : "", kMaxFieldBytes));
}

}  // namespace

std::optional<LogFormat> ParseLogFormat(std::string_view name) {
  if (name == "text") return LogFormat::kText;
  if (name == "json") return LogFormat::kJson;
  return std::nullopt;
}

LogField LogField::Text(std::string key, std::string value) {
  return {std::move(key), std::move(value), std::nullopt};
}

LogField LogField::Number(std::string key, double value, int decimals) {
  const double scale = std::pow(10.0, decimals);
  const double rounded = std::round(value * scale) / scale;
  return {std::move(key), fmt::format("{:.{}f}", rounded, decimals), rounded};
}

ScopedLogFields::ScopedLogFields(std::vector<LogField> fields)
    : fields_(std::move(fields)), outer_(innermost_fields) {
  innermost_fields = this;
}

ScopedLogFields::~ScopedLogFields() {
  innermost_fields = outer_;
}

std::vector<const LogField*> CurrentLogFields() {
  std::vector<const ScopedLogFields*> scopes;
  for (const ScopedLogFields* scope = innermost_fields; scope != nullptr; scope = scope->outer_) {
    scopes.push_back(scope);
  }
  // Innermost first to find which copy of a key wins, then put back in outermost-first order.
  std::unordered_set<std::string_view> seen;
  std::vector<const LogField*> kept;
  for (const ScopedLogFields* scope : scopes) {
    for (std::size_t i = scope->fields_.size(); i-- > 0;) {
      const LogField& field = scope->fields_[i];
      if (seen.insert(field.key).second) kept.push_back(&field);
    }
  }
  return {kept.rbegin(), kept.rend()};
}

void AppendTextFields(std::string& out) {
  for (const LogField* field : CurrentLogFields()) {
    std::string value = core::EscapeText(field->text, kMaxFieldBytes);
    const bool quote = value.empty() || value.find_first_of(" \"=") != std::string::npos;
    out += ' ';
    out += field->key;
    out += '=';
    if (!quote) {
      out += value;
      continue;
    }
    out += '"';
    for (const char c : value) {
      if (c == '"') out += '\\';
      out += c;
    }
    out += '"';
  }
}

std::unique_ptr<spdlog::formatter> MakeLogFormatter(LogFormat format) {
  return std::make_unique<LineFormatter>(format);
}

std::shared_ptr<spdlog::logger> MakeStderrLogger(const std::string& name, LogFormat format) {
  std::shared_ptr<spdlog::logger> logger =
      format == LogFormat::kJson ? spdlog::stderr_logger_mt(name) : spdlog::stderr_color_mt(name);
  logger->set_formatter(MakeLogFormatter(format));
  return logger;
}

void RouteGrpcLogsToSpdlog() {
  gpr_set_log_function(LogFromGrpc);
}

}  // namespace zermelo::server
