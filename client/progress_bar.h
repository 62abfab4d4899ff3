// The live progress line on stderr while a plan or departure search streams: stage, percentage,
// settled vertices, elapsed time and the server's detail. On a terminal it is redrawn in place
// with '\r'; otherwise one line is printed per stage change. Disabled, it prints nothing
// (--quiet, --json). Not thread-safe: one stream's reader owns it.
#pragma once

#include <ostream>
#include <string>

#include "zermelo/v1/mission.pb.h"

namespace zermelo::client {

// "searching" for STAGE_SEARCHING.
std::string StageName(zermelo::v1::Stage stage);

// "[########............]  42% searching  12 345 settled  3.2 s  leg 2 of 3"
std::string FormatProgress(const zermelo::v1::Progress& progress);

class ProgressBar {
 public:
  ProgressBar(std::ostream& out, bool terminal, bool enabled)
      : out_(out), terminal_(terminal), enabled_(enabled) {}

  void Update(const zermelo::v1::Progress& progress);
  // Ends a redrawn line (so what follows starts on its own line). Idempotent.
  void Finish();
  // The last frame once the result is in, naming the stage planning ended in (the result's
  // termination_stage): full and "done" when it ran to its end, else "stopped" where it was.
  // Nothing when no progress was shown.
  void Complete(zermelo::v1::Stage last_stage, bool stopped);
  // Prints a line of its own (a departure sample) without garbling the redrawn bar.
  void PrintLine(const std::string& line);

 private:
  std::ostream& out_;
  bool terminal_;
  bool enabled_;
  bool drawn_ = false;  // a '\r' line is on screen
  std::size_t drawn_width_ = 0;
  zermelo::v1::Stage last_stage_ = zermelo::v1::STAGE_UNSPECIFIED;
  zermelo::v1::Progress last_;
};

}  // namespace zermelo::client
