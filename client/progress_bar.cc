#include "client/progress_bar.h"

#include <algorithm>
#include <array>
#include <cinttypes>
#include <cmath>
#include <cstdio>

#include "client/shown_text.h"
#include "client/time_text.h"

namespace zermelo::client {

std::string StageName(zermelo::v1::Stage stage) {
  switch (stage) {
    case zermelo::v1::STAGE_QUEUED:
      return "queued";
    case zermelo::v1::STAGE_LOADING:
      return "loading forecast";
    case zermelo::v1::STAGE_PREPARING:
      return "preparing";
    case zermelo::v1::STAGE_SEARCHING:
      return "searching";
    case zermelo::v1::STAGE_SMOOTHING:
      return "smoothing";
    case zermelo::v1::STAGE_REFINING:
      return "refining";
    case zermelo::v1::STAGE_DEPARTURE:
      return "departure times";
    case zermelo::v1::STAGE_EXPORTING:
      return "exporting";
    default:
      return "working";
  }
}

std::string FormatProgress(const zermelo::v1::Progress& progress) {
  constexpr int kWidth = 20;
  const double fraction =
      std::isfinite(progress.fraction()) ? std::clamp(progress.fraction(), 0.0, 1.0) : 0.0;
  const auto filled = static_cast<int>(std::lround(fraction * kWidth));
  std::string bar = "[" + std::string(static_cast<std::size_t>(filled), '#') +
                    std::string(static_cast<std::size_t>(kWidth - filled), '.') + "]";
  std::array<char, 160> buffer{};
  std::snprintf(buffer.data(), buffer.size(), " %3d%% %s  %" PRId64 " settled  %.1f s",
                static_cast<int>(std::lround(fraction * 100.0)),
                StageName(progress.stage()).c_str(), progress.settled_vertices(),
                ToSeconds(progress.elapsed()));
  bar += buffer.data();
  if (!progress.detail().empty()) bar += "  " + Shown(progress.detail());
  return bar;
}

void ProgressBar::Update(const zermelo::v1::Progress& progress) {
  if (!enabled_) return;
  last_ = progress;
  const std::string line = FormatProgress(progress);
  if (terminal_) {
    const std::size_t pad = drawn_width_ > line.size() ? drawn_width_ - line.size() : 0;
    out_ << '\r' << line << std::string(pad, ' ') << std::flush;
    drawn_ = true;
    drawn_width_ = line.size();
  } else if (progress.stage() != last_stage_) {
    out_ << line << '\n' << std::flush;
  }
  last_stage_ = progress.stage();
}

void ProgressBar::Finish() {
  if (enabled_ && drawn_) out_ << '\n' << std::flush;
  drawn_ = false;
  drawn_width_ = 0;
}

void ProgressBar::Complete(zermelo::v1::Stage last_stage, bool stopped) {
  if (!enabled_ || last_stage_ == zermelo::v1::STAGE_UNSPECIFIED) return;
  zermelo::v1::Progress last = last_;
  if (last_stage != zermelo::v1::STAGE_UNSPECIFIED) last.set_stage(last_stage);
  if (!stopped) last.set_fraction(1.0);
  last.set_detail(stopped ? "stopped here" : "done");
  const std::string line = FormatProgress(last);
  if (terminal_) {
    const std::size_t pad = drawn_width_ > line.size() ? drawn_width_ - line.size() : 0;
    out_ << '\r' << line << std::string(pad, ' ') << '\n' << std::flush;
  } else {
    out_ << line << '\n' << std::flush;
  }
  drawn_ = false;
  drawn_width_ = 0;
}

void ProgressBar::PrintLine(const std::string& line) {
  if (!enabled_) return;
  const bool redraw = drawn_;
  Finish();
  out_ << line << '\n';
  if (redraw) Update(last_);
}

}  // namespace zermelo::client
