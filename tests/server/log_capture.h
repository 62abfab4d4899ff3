// Captures what the server logs through spdlog's default logger while it is alive, for tests of
// log lines. One at a time (the default logger is global).
#pragma once

#include <chrono>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <spdlog/sinks/base_sink.h>
#include <spdlog/spdlog.h>

#include "server/log_format.h"

namespace zermelo::server::test {

// Keeps each line as "level message" plus the text format's fields (" key=value ...").
class LineSink : public spdlog::sinks::base_sink<std::mutex> {
 public:
  std::vector<std::string> Lines() {
    const std::lock_guard lock(mutex_);
    return lines_;
  }

 protected:
  void sink_it_(const spdlog::details::log_msg& msg) override {
    std::string line(spdlog::level::to_string_view(msg.level).data(),
                     spdlog::level::to_string_view(msg.level).size());
    line += ' ';
    line.append(msg.payload.data(), msg.payload.size());
    AppendTextFields(line);
    lines_.push_back(std::move(line));
  }
  void flush_() override {}

 private:
  std::vector<std::string> lines_;
};

class LogCapture {
 public:
  LogCapture() : previous_(spdlog::default_logger()), sink_(std::make_shared<LineSink>()) {
    auto logger = std::make_shared<spdlog::logger>("capture", sink_);
    logger->set_level(spdlog::level::trace);
    spdlog::set_default_logger(logger);
  }
  // The capture logger outlives this object: spdlog's free functions log through a raw pointer
  // to the default logger, so a server thread may still be inside the sink when the default is
  // swapped back (UBSan saw LineSink half destroyed under a call's log line).
  ~LogCapture() {
    RetiredLoggers().push_back(spdlog::default_logger());
    spdlog::set_default_logger(previous_);
  }
  LogCapture(const LogCapture&) = delete;
  LogCapture& operator=(const LogCapture&) = delete;

  // The lines so far that contain `text`.
  std::vector<std::string> LinesWith(const std::string& text) {
    std::vector<std::string> out;
    for (std::string& line : sink_->Lines()) {
      if (line.find(text) != std::string::npos) out.push_back(std::move(line));
    }
    return out;
  }
  // The first line with `text`, waiting for it: a call's log line is written when gRPC is done
  // with the call, which may be after the client has its status. Empty if none came in 30 s.
  std::string WaitForLine(const std::string& text) {
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (std::chrono::steady_clock::now() < give_up) {
      std::vector<std::string> lines = LinesWith(text);
      if (!lines.empty()) return lines.front();
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return {};
  }

 private:
  static std::vector<std::shared_ptr<spdlog::logger>>& RetiredLoggers() {
    static std::vector<std::shared_ptr<spdlog::logger>> retired;
    return retired;
  }

  std::shared_ptr<spdlog::logger> previous_;
  std::shared_ptr<LineSink> sink_;
};

}  // namespace zermelo::server::test
