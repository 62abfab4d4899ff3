#include "plan/plan_writers.h"

#include <array>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <regex>
#include <utility>

#include "core/common/status_macros.h"
#include "core/formats/csv.h"
#include "core/formats/geojson.h"
#include "core/formats/gpx.h"
#include "core/formats/kml.h"
#include "core/formats/seaglider_targets.h"
#include "core/formats/slocum_goto.h"
#include "core/mission/mission_map.h"
#include "plan/flag_parsing.h"

namespace zermelo::plan {
namespace {

using core::Result;
using core::Status;

Status WriteFile(std::string_view flag, const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) return FlagError(flag, "cannot write " + Quote(path));
  return core::OkStatus();
}

Status WriteGoto(const std::string& path, const core::Plan& plan,
                 std::vector<std::string>& written) {
  const std::filesystem::path file(path);
  static const std::regex kName("goto_l([0-9][0-9])\\.ma", std::regex::icase);
  std::smatch match;
  const std::string name = file.filename().string();
  if (!std::regex_match(name, match, kName)) {
    return FlagError("--write-goto",
                     "the file must be named goto_lNN.ma, NN the list number the "
                     "mission loads (got " +
                         Quote(name) + ")");
  }
  core::GotoListOptions options;
  options.list_number = std::stoi(match[1].str());
  const Result<std::vector<core::GotoFile>> files = core::WriteGotoLists(plan, options);
  if (!files.ok()) return FlagError("--write-goto", files.status().message());
  for (const core::GotoFile& f : *files) {
    const std::string out = (file.parent_path() / f.file_name).string();
    RETURN_IF_ERROR(WriteFile("--write-goto", out, f.text));
    written.push_back(out);
  }
  return core::OkStatus();
}

}  // namespace

bool WantsOutputs(const OutputFlags& o) {
  return o.goto_file || o.geojson || o.kml || o.gpx || o.csv || o.targets || o.svg;
}

Result<std::vector<std::string>> WriteOutputs(const OutputFlags& outputs,
                                              const core::MissionResult& result) {
  std::vector<std::string> written;
  if (!WantsOutputs(outputs)) return written;
  const core::Plan& plan = result.plan;
  if (result.outcome == core::MissionOutcome::kUnreachable) {
    return core::InvalidArgument("no plan to write: the mission was not reached");
  }
  if (outputs.goto_file) {
    RETURN_IF_ERROR(WriteGoto(*outputs.goto_file, plan, written));
  }
  const std::array<std::pair<std::string_view, const std::optional<std::string>*>, 6> flags = {
      {{"--geojson", &outputs.geojson},
       {"--kml", &outputs.kml},
       {"--gpx", &outputs.gpx},
       {"--csv", &outputs.csv},
       {"--targets", &outputs.targets},
       {"--svg", &outputs.svg}}};
  for (const auto& [flag, path] : flags) {
    if (!*path) continue;
    Result<std::string> text = core::InvalidArgument("unknown writer");
    if (flag == "--geojson") text = core::WriteGeoJson(plan);
    if (flag == "--kml") text = core::WriteKml(plan);
    if (flag == "--gpx") text = core::WriteGpx(plan);
    if (flag == "--csv") text = core::WriteCsv(plan);
    if (flag == "--targets") text = core::WriteSeagliderTargets(plan, {});
    if (flag == "--svg") text = core::RenderMissionMap(result);
    if (!text.ok()) return FlagError(flag, text.status().message());
    RETURN_IF_ERROR(WriteFile(flag, **path, *text));
    written.push_back(**path);
  }
  return written;
}

}  // namespace zermelo::plan
