#include "core/formats/slocum_goto.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <system_error>

#include "core/common/format.h"
#include "core/common/safe_text.h"
#include "core/common/status_macros.h"
#include "core/common/utc_time.h"
#include "core/formats/export_text.h"
#include "core/formats/webb_ddmm.h"
#include "core/plan/plan_check.h"

namespace zermelo::core {
namespace {

constexpr double kMinCaptureRadiusM = 10.0;  // "#! min = 10.0" in SFMC's own files

std::string GotoFileName(int list_number) {
  std::array<char, 16> buffer{};
  const int n = std::snprintf(buffer.data(), buffer.size(), "goto_l%02d.ma", list_number);
  return {buffer.data(), static_cast<std::size_t>(std::clamp(n, 0, 15))};
}

std::string_view Trim(std::string_view s) {
  const auto is_space = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

bool EqualsIgnoreCase(std::string_view a, std::string_view b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](char x, char y) {
    return std::tolower(static_cast<unsigned char>(x)) ==
           std::tolower(static_cast<unsigned char>(y));
  });
}

bool StartsWithIgnoreCase(std::string_view s, std::string_view prefix) {
  return s.size() >= prefix.size() && EqualsIgnoreCase(s.substr(0, prefix.size()), prefix);
}

std::vector<std::string_view> SplitWhitespace(std::string_view s) {
  std::vector<std::string_view> tokens;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i])) != 0) ++i;
    const std::size_t begin = i;
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i])) == 0) ++i;
    if (i > begin) tokens.push_back(s.substr(begin, i - begin));
  }
  return tokens;
}

std::optional<double> ParseDouble(std::string_view token) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  double value = 0.0;
  const char* const end = token.data() + token.size();
  const auto [stop, error] = std::from_chars(token.data(), end, value);
  if (token.empty() || error != std::errc() || stop != end || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

// Where the parser is in the file.
enum class Section { kBeforeHeader, kOutside, kArgs, kWaypoints };

struct WaypointLine {
  int line = 0;
  LonLat lon_lat;
};

class GotoListParser {
 public:
  explicit GotoListParser(std::string_view source_name) : source_(source_name) {}

  Status ParseLine(int line, std::string_view raw) {
    std::string_view text = raw;
    if (const std::size_t hash = text.find('#'); hash != std::string_view::npos) {
      text = text.substr(0, hash);
    }
    text = Trim(text);
    if (text.empty()) return OkStatus();
    switch (section_) {
      case Section::kBeforeHeader:
        return ParseHeader(line, text);
      case Section::kOutside:
        if (EqualsIgnoreCase(text, "<start:b_arg>")) {
          section_ = Section::kArgs;
          args_line_ = line;
        } else if (EqualsIgnoreCase(text, "<start:waypoints>")) {
          if (waypoints_line_ != 0) return Error(line, "a second <start:waypoints> block");
          section_ = Section::kWaypoints;
          waypoints_line_ = line;
        }
        return OkStatus();  // anything else outside the blocks is ignored, as the firmware does
      case Section::kArgs:
        return ParseArg(line, text);
      case Section::kWaypoints:
        return ParseWaypoint(line, text);
    }
    return OkStatus();
  }

  Result<GotoList> Finish(int last_line) {
    if (section_ == Section::kBeforeHeader) {
      return Error(last_line, "no behavior_name=goto_list header (the file has no content)");
    }
    if (section_ == Section::kArgs) {
      return Error(args_line_, "<start:b_arg> has no <end:b_arg>");
    }
    if (section_ == Section::kWaypoints) {
      return Error(waypoints_line_, "<start:waypoints> has no <end:waypoints>");
    }
    if (waypoints_line_ == 0) return Error(last_line, "no <start:waypoints> block");
    if (num_waypoints_line_ == 0) {
      return Error(args_line_ != 0 ? args_line_ : last_line,
                   "no b_arg: num_waypoints(nodim), the number of waypoint lines to use");
    }
    const auto declared = static_cast<std::size_t>(list_.num_waypoints);
    if (lines_.size() < declared) {
      return Error(waypoints_end_line_, "the waypoint block has " + std::to_string(lines_.size()) +
                                            " lines but num_waypoints(nodim) on line " +
                                            std::to_string(num_waypoints_line_) + " is " +
                                            std::to_string(declared));
    }
    if (lines_.size() > declared) {
      list_.warnings.push_back(
          source_ + ":" + std::to_string(lines_[declared].line) + ": " +
          std::to_string(lines_.size()) + " waypoint lines but num_waypoints(nodim) is " +
          std::to_string(declared) + ": the glider uses the first " + std::to_string(declared) +
          ", so lines " + std::to_string(lines_[declared].line) + ".." +
          std::to_string(lines_.back().line) + " are ignored");
    }
    if (list_.initial_wpt < -2 || list_.initial_wpt >= list_.num_waypoints) {
      return Error(initial_wpt_line_, "initial_wpt(enum) must be -2, -1 or 0.." +
                                          std::to_string(list_.num_waypoints - 1) + " (got " +
                                          std::to_string(list_.initial_wpt) + ")");
    }
    for (std::size_t k = 0; k < declared; ++k) list_.waypoints.push_back(lines_[k].lon_lat);
    return std::move(list_);
  }

 private:
  Status Error(int line, const std::string& reason) const {
    return InvalidArgument(source_ + ":" + std::to_string(line) + ": " + reason);
  }

  Status ParseHeader(int line, std::string_view text) {
    const std::size_t eq = text.find('=');
    if (eq == std::string_view::npos ||
        !EqualsIgnoreCase(Trim(text.substr(0, eq)), "behavior_name") ||
        !EqualsIgnoreCase(Trim(text.substr(eq + 1)), "goto_list")) {
      return Error(line,
                   "expected the header behavior_name=goto_list (got " + QuoteText(text) + ")");
    }
    section_ = Section::kOutside;
    return OkStatus();
  }

  Status ParseArg(int line, std::string_view text) {
    if (EqualsIgnoreCase(text, "<end:b_arg>")) {
      section_ = Section::kOutside;
      return OkStatus();
    }
    if (text.front() == '<') {
      return Error(line, QuoteText(text) + " inside the b_arg block");
    }
    if (!StartsWithIgnoreCase(text, "b_arg:")) {
      return Error(line, "expected 'b_arg: name(unit) value' (got " + QuoteText(text) + ")");
    }
    const std::vector<std::string_view> tokens = SplitWhitespace(text.substr(6));
    if (tokens.size() != 2 || tokens[0].find('(') == std::string_view::npos ||
        tokens[0].back() != ')') {
      return Error(line, "expected 'b_arg: name(unit) value' (got " + QuoteText(text) + ")");
    }
    const std::string name(tokens[0]);
    const std::string shown_name = EscapeText(name);  // outside text: escaped and bounded
    const std::string shown_value = EscapeText(tokens[1]);
    const std::optional<double> value = ParseDouble(tokens[1]);
    if (!value) {
      return Error(line, shown_name + ": value " + QuoteText(tokens[1]) + " is not a number");
    }
    for (const auto& [seen, ignored] : list_.b_args) {
      if (EqualsIgnoreCase(seen, name)) return Error(line, shown_name + " given twice");
    }
    list_.b_args.emplace_back(name, *value);

    const auto integer = [&](int& out) -> Status {
      if (*value != std::floor(*value) || std::fabs(*value) > 1e6) {
        return Error(line, shown_name + " must be an integer (got " + shown_value + ")");
      }
      out = static_cast<int>(*value);
      return OkStatus();
    };
    if (EqualsIgnoreCase(name, "num_waypoints(nodim)")) {
      num_waypoints_line_ = line;
      RETURN_IF_ERROR(integer(list_.num_waypoints));
      if (list_.num_waypoints < 1) {
        return Error(line, name + " must be at least 1 (got " + shown_value + ")");
      }
      return OkStatus();
    }
    if (EqualsIgnoreCase(name, "num_legs_to_run(nodim)")) return integer(list_.num_legs_to_run);
    if (EqualsIgnoreCase(name, "initial_wpt(enum)")) {
      initial_wpt_line_ = line;
      return integer(list_.initial_wpt);
    }
    if (EqualsIgnoreCase(name, "list_when_wpt_dist(m)")) {
      if (*value <= 0.0) {
        return Error(line, name + " must be positive (got " + shown_value + ")");
      }
      list_.capture_radius_m = *value;
    }
    return OkStatus();
  }

  Status ParseWaypoint(int line, std::string_view text) {
    if (EqualsIgnoreCase(text, "<end:waypoints>")) {
      section_ = Section::kOutside;
      waypoints_end_line_ = line;
      return OkStatus();
    }
    if (text.front() == '<') {
      return Error(line, QuoteText(text) + " inside the waypoints block");
    }
    const std::vector<std::string_view> tokens = SplitWhitespace(text);
    if (tokens.size() != 2) {
      return Error(line,
                   "a waypoint line must be 'longitude latitude' (got " + QuoteText(text) + ")");
    }
    const Result<double> lon = ParseWebbDdmm(tokens[0], WebbAxis::kLongitude, "longitude");
    if (!lon.ok()) return Error(line, lon.status().message());
    const Result<double> lat = ParseWebbDdmm(tokens[1], WebbAxis::kLatitude, "latitude");
    if (!lat.ok()) return Error(line, lat.status().message());
    lines_.push_back({line, LonLat{*lon, *lat}});
    return OkStatus();
  }

  std::string source_;
  Section section_ = Section::kBeforeHeader;
  GotoList list_;
  std::vector<WaypointLine> lines_;
  int args_line_ = 0;
  int waypoints_line_ = 0;
  int waypoints_end_line_ = 0;
  int num_waypoints_line_ = 0;
  int initial_wpt_line_ = 0;
};

std::string NumLegsComment(int num_legs_to_run) {
  if (num_legs_to_run == -2) return "traverse the list once";
  if (num_legs_to_run == -1) return "loop through the list";
  return "run " + std::to_string(num_legs_to_run) + " legs";
}

}  // namespace

Status GotoListOptions::Validate() const {
  if (list_number < 0 || list_number > 99) {
    return InvalidArgument("list_number: must be within 0..99 (got " + std::to_string(list_number) +
                           ")");
  }
  if (max_waypoints_per_file < 1) {
    return InvalidArgument("max_waypoints_per_file: must be at least 1 (got " +
                           std::to_string(max_waypoints_per_file) + ")");
  }
  if (!(capture_radius_m >= kMinCaptureRadiusM) || !std::isfinite(capture_radius_m)) {
    return InvalidArgument("capture_radius_m: must be finite and at least " +
                           FormatNumber(kMinCaptureRadiusM) + " m, the firmware's minimum (got " +
                           FormatNumber(capture_radius_m) + ")");
  }
  if (num_legs_to_run < -2 || num_legs_to_run == 0) {
    return InvalidArgument(
        "num_legs_to_run: must be -2 (traverse once), -1 (loop) or a positive count (got " +
        std::to_string(num_legs_to_run) + ")");
  }
  return OkStatus();
}

Result<std::vector<GotoFile>> WriteGotoLists(const Plan& plan, const GotoListOptions& options) {
  RETURN_IF_ERROR(options.Validate());
  RETURN_IF_ERROR(CheckExportablePlan(plan, "goto_list"));
  const std::size_t targets = plan.waypoints.size() - 1;  // the start is where the glider is
  const auto per_file = static_cast<std::size_t>(options.max_waypoints_per_file);
  const std::size_t files = (targets + per_file - 1) / per_file;
  if (options.list_number + static_cast<int>(files) - 1 > 99) {
    return InvalidArgument("list_number: " + std::to_string(options.list_number) +
                           " leaves no room for " + std::to_string(files) + " files of at most " +
                           std::to_string(per_file) + " waypoints below goto_l99.ma");
  }
  if (files > 1 && options.num_legs_to_run == -1) {
    return InvalidArgument("num_legs_to_run: -1 (loop) would loop inside each of the " +
                           std::to_string(files) + " files the " + std::to_string(targets) +
                           " waypoints need; raise max_waypoints_per_file or use -2");
  }

  std::vector<GotoFile> out;
  for (std::size_t f = 0; f < files; ++f) {
    const std::size_t first = 1 + f * per_file;  // plan waypoint indices [first, last]
    const std::size_t last = std::min(targets, first + per_file - 1);
    const int number = options.list_number + static_cast<int>(f);
    std::ostringstream text;
    text << "behavior_name=goto_list\n";
    text << "# Written by Zermelo: time-optimal plan over '" << OneLine(plan.field) << "' at "
         << FormatNumber(plan.speed) << " m/s through the water\n";
    text << "# " << GotoFileName(number) << ": plan waypoints " << first << ".." << last << " of "
         << targets;
    if (f + 1 < files) text << " (continues in " << GotoFileName(number + 1) << ")";
    text << "\n";
    const PlanWaypoint& from = plan.waypoints[first - 1];
    text << "# "
         << (f == 0 ? "Depart " : "Starts from plan waypoint " + std::to_string(first - 1) + " at ")
         << FormatRfc3339(from.time) << " from lon " << FormatFixed(from.lon_lat.lon_deg, 6)
         << ", lat " << FormatFixed(from.lon_lat.lat_deg, 6) << "\n";
    text << "# Plan ETA at the last goal " << FormatRfc3339(plan.arrival_time()) << ", travel time "
         << FormatFixed(plan.travel_time / 3600.0, 2) << " h\n";
    for (const std::string& warning : plan.warnings) {
      text << "# Plan warning: " << OneLine(warning) << "\n";
    }
    text << "# Waypoints: longitude [-]DDDMM.MMMM then latitude [-]DDMM.MMMM, negative W / S\n\n";
    text << "<start:b_arg>\n";
    text << "\tb_arg: num_legs_to_run(nodim) " << options.num_legs_to_run << " # "
         << NumLegsComment(options.num_legs_to_run) << "\n";
    text << "\tb_arg: start_when(enum) 0 # BAW_IMMEDIATELY\n";
    text << "\tb_arg: list_stop_when(enum) 7 # BAW_WHEN_WPT_DIST\n";
    text << "\tb_arg: list_when_wpt_dist(m) " << FormatNumber(options.capture_radius_m)
         << " # capture radius\n";
    text << "\tb_arg: initial_wpt(enum) 0 # the first line\n";
    text << "\tb_arg: num_waypoints(nodim) " << (last - first + 1) << "\n";
    text << "<end:b_arg>\n";
    text << "<start:waypoints>\n";
    for (std::size_t k = first; k <= last; ++k) {
      const PlanWaypoint& w = plan.waypoints[k];
      text << FormatWebbDdmm(w.lon_lat.lon_deg, WebbAxis::kLongitude) << "\t"
           << FormatWebbDdmm(w.lon_lat.lat_deg, WebbAxis::kLatitude) << " # wpt " << k << " ETA "
           << FormatRfc3339(w.time) << (w.is_goal ? " goal" : "") << "\n";
    }
    text << "<end:waypoints>\n";
    out.push_back({GotoFileName(number), text.str()});
  }
  return out;
}

Result<GotoList> ParseGotoList(std::string_view text, std::string_view source_name) {
  GotoListParser parser(source_name);
  int line = 0;
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string_view::npos) end = text.size();
    ++line;
    RETURN_IF_ERROR(parser.ParseLine(line, text.substr(begin, end - begin)));
    begin = end + 1;
  }
  return parser.Finish(std::max(line, 1));
}

Result<GotoList> ReadGotoList(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return NotFound(path + ": cannot open the goto_list file");
  std::ostringstream contents;
  contents << file.rdbuf();
  if (file.bad()) return NotFound(path + ": cannot read the goto_list file");
  return ParseGotoList(contents.str(), path);
}

}  // namespace zermelo::core
