// core::ParseGotoList (core/formats/slocum_goto.h): Slocum goto_lNN.ma files, from a pilot's disk
// or a request's goals_goto. Properties: a parsed list holds num_waypoints finite waypoints within
// +-180 / +-90 degrees; written back as a goto list (Webb numbers, FormatWebbDdmm) it parses to the
// same waypoints within half a written unit; an error is INVALID_ARGUMENT "<name>:<line>: ..." and
// echoes the file's text escaped and bounded (one line of valid UTF-8, no control characters).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/common/safe_text.h"
#include "core/formats/slocum_goto.h"
#include "core/formats/webb_ddmm.h"
#include "fuzz/fuzz_check.h"

namespace {

using zermelo::core::GotoList;
using zermelo::core::Result;

constexpr std::string_view kName = "goto_l10.ma";

bool HasControlCharacter(std::string_view text) {
  return std::ranges::any_of(text, [](char c) {
    const auto byte = static_cast<unsigned char>(c);
    return byte < 0x20 || byte == 0x7f;
  });
}

std::string Rewritten(const GotoList& list) {
  std::string text = "behavior_name=goto_list\n<start:b_arg>\nb_arg: num_waypoints(nodim) " +
                     std::to_string(list.waypoints.size()) + "\n<end:b_arg>\n<start:waypoints>\n";
  for (const auto& p : list.waypoints) {
    text += zermelo::core::FormatWebbDdmm(p.lon_deg, zermelo::core::WebbAxis::kLongitude) + " " +
            zermelo::core::FormatWebbDdmm(p.lat_deg, zermelo::core::WebbAxis::kLatitude) + "\n";
  }
  return text + "<end:waypoints>\n";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = zermelo::fuzz::AsText(data, size);
  const Result<GotoList> list = zermelo::core::ParseGotoList(text, kName);
  if (!list.ok()) {
    const std::string& message = list.status().message();
    FUZZ_CHECK(list.status().code() == zermelo::core::StatusCode::kInvalidArgument, message);
    FUZZ_CHECK(message.starts_with(std::string(kName) + ":"), message);
    FUZZ_CHECK(zermelo::core::IsValidUtf8(message) && !HasControlCharacter(message), message);
    // The reason with at most two echoed tokens of kEchoBytes input bytes each, whatever the
    // line's length; an escaped byte (\xNN) takes 4 characters, the cut note about 30.
    FUZZ_CHECK(message.size() <= 2 * (4 * zermelo::core::kEchoBytes + 32) + 200, message);
    return 0;
  }
  FUZZ_CHECK(list->num_waypoints >= 1, text);
  FUZZ_CHECK(list->waypoints.size() == static_cast<std::size_t>(list->num_waypoints), text);
  for (const auto& p : list->waypoints) {
    FUZZ_CHECK(std::isfinite(p.lon_deg) && std::fabs(p.lon_deg) <= 180.0, text);
    FUZZ_CHECK(std::isfinite(p.lat_deg) && std::fabs(p.lat_deg) <= 90.0, text);
  }
  for (const std::string& warning : list->warnings) {
    FUZZ_CHECK(zermelo::core::IsValidUtf8(warning) && !HasControlCharacter(warning), warning);
  }
  const std::string rewritten = Rewritten(*list);
  const Result<GotoList> again = zermelo::core::ParseGotoList(rewritten, kName);
  FUZZ_CHECK(again.ok(), rewritten + (again.ok() ? "" : "\n" + again.status().message()));
  FUZZ_CHECK(again->waypoints.size() == list->waypoints.size(), rewritten);
  for (std::size_t k = 0; k < list->waypoints.size(); ++k) {
    const double tolerance = 0.5e-4 / 60.0 + 1e-9;
    FUZZ_CHECK(std::fabs(again->waypoints[k].lon_deg - list->waypoints[k].lon_deg) <= tolerance,
               rewritten);
    FUZZ_CHECK(std::fabs(again->waypoints[k].lat_deg - list->waypoints[k].lat_deg) <= tolerance,
               rewritten);
  }
  return 0;
}
