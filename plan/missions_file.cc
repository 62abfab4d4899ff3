#include "plan/missions_file.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <string_view>
#include <utility>

#include <nlohmann/json.hpp>

#include "core/common/safe_text.h"
#include "core/common/status_macros.h"

namespace zermelo::plan {
namespace {

using json = nlohmann::ordered_json;

constexpr std::size_t kMaxIdLength = 64;

bool IsFlagName(std::string_view key) {
  if (key.empty() || key.size() > 40 || key.front() < 'a' || key.front() > 'z') return false;
  return std::all_of(key.begin(), key.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-';
  });
}

bool IsValidId(std::string_view id) {
  if (id.empty() || id.size() > kMaxIdLength || id.front() == '.') return false;
  return std::all_of(id.begin(), id.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
           c == '_' || c == '-';
  });
}

bool IsOutputFileKey(std::string_view key) {
  return std::find(kOutputFileKeys.begin(), kOutputFileKeys.end(), key) != kOutputFileKeys.end();
}

// A scalar as the text of a flag value: strings as they are, numbers as JSON writes them.
core::Result<std::string> ScalarText(const json& value, const std::string& where) {
  if (value.is_string()) return value.get<std::string>();
  if (value.is_number()) return value.dump();
  return core::InvalidArgument(where + ": must be a string or a number");
}

// One key's value as arguments; an empty list for false and null.
core::Result<std::vector<std::string>> KeyArguments(const std::string& key, const json& value,
                                                    const std::string& where,
                                                    const std::string& out_dir) {
  const auto option = [&](std::string text) {
    if (IsOutputFileKey(key) && !text.empty() && std::filesystem::path(text).is_relative()) {
      text = (std::filesystem::path(out_dir) / text).string();
    }
    return "--" + key + "=" + text;
  };
  if (value.is_null() || (value.is_boolean() && !value.get<bool>())) {
    return std::vector<std::string>{};
  }
  if (value.is_boolean()) return std::vector<std::string>{"--" + key};
  if (value.is_array()) {
    std::vector<std::string> args;
    for (const json& item : value) {
      ASSIGN_OR_RETURN(std::string text, ScalarText(item, where + "[]"));
      args.push_back(option(std::move(text)));
    }
    return args;
  }
  ASSIGN_OR_RETURN(std::string text, ScalarText(value, where));
  return std::vector<std::string>{option(std::move(text))};
}

// The keys of a "defaults" or mission object, checked, in the file's order.
core::Status CollectKeys(const json& object, const std::string& where, bool is_mission,
                         std::vector<std::pair<std::string, json>>& keys) {
  for (const auto& [key, value] : object.items()) {
    if (is_mission && key == "id") continue;
    const std::string field = where + "." + core::EscapeText(key, 40);
    if (!IsFlagName(key)) {
      return core::InvalidArgument(field + ": not a zermelo-plan flag's name");
    }
    if (key == "json" || key == "output" || key == "missions" || key == "out-dir" ||
        key == "shard-index" || key == "shard-count" || key == "resume") {
      return core::InvalidArgument(field + ": batch planning sets this itself");
    }
    keys.emplace_back(key, value);
  }
  return core::OkStatus();
}

}  // namespace

core::Result<std::vector<PlannedMission>> ParseMissionsFile(const std::string& text,
                                                            const std::string& out_dir) {
  const json file = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (file.is_discarded()) return core::InvalidArgument("missions file: not valid JSON");
  if (!file.is_object()) return core::InvalidArgument("missions file: must be a JSON object");
  for (const auto& [key, value] : file.items()) {
    if (key != "defaults" && key != "missions") {
      return core::InvalidArgument("missions file: unknown key " + core::QuoteText(key, 40) +
                                   " (defaults, missions)");
    }
  }
  std::vector<std::pair<std::string, json>> defaults;
  if (file.contains("defaults")) {
    if (!file["defaults"].is_object()) return core::InvalidArgument("defaults: must be an object");
    if (core::Status s = CollectKeys(file["defaults"], "defaults", false, defaults); !s.ok()) {
      return s;
    }
  }
  if (!file.contains("missions") || !file["missions"].is_array() || file["missions"].empty()) {
    return core::InvalidArgument("missions: must be a non-empty array");
  }
  std::vector<PlannedMission> missions;
  std::set<std::string> ids;
  const json& list = file["missions"];
  for (std::size_t i = 0; i < list.size(); ++i) {
    const json& entry = list[i];
    const std::string where = "missions[" + std::to_string(i) + "]";
    if (!entry.is_object()) return core::InvalidArgument(where + ": must be an object");
    if (!entry.contains("id") || !entry["id"].is_string() ||
        !IsValidId(entry["id"].get<std::string>())) {
      return core::InvalidArgument(where +
                                   ".id: must be 1 to 64 of A-Z a-z 0-9 . _ - (not starting "
                                   "with '.'); it names the mission's result file");
    }
    PlannedMission mission{entry["id"].get<std::string>(), {}};
    if (!ids.insert(mission.id).second) {
      return core::InvalidArgument(where + ".id: '" + mission.id + "' is used twice");
    }
    std::vector<std::pair<std::string, json>> own;
    if (core::Status s = CollectKeys(entry, "missions[" + mission.id + "]", true, own); !s.ok()) {
      return s;
    }
    // Defaults first, minus the keys the mission sets; the command line is then the mission's.
    std::map<std::string, json> merged;
    std::vector<std::string> order;
    for (const auto& [key, value] : defaults) {
      merged[key] = value;
      order.push_back(key);
    }
    for (const auto& [key, value] : own) {
      if (!merged.contains(key)) order.push_back(key);
      merged[key] = value;
    }
    for (const std::string& key : order) {
      ASSIGN_OR_RETURN(
          std::vector<std::string> args,
          KeyArguments(key, merged[key], "missions[" + mission.id + "]." + key, out_dir));
      mission.args.insert(mission.args.end(), args.begin(), args.end());
    }
    missions.push_back(std::move(mission));
  }
  return missions;
}

std::vector<std::size_t> ShardMissions(std::size_t missions, std::size_t index, std::size_t count) {
  std::vector<std::size_t> mine;
  for (std::size_t i = index; count > 0 && i < missions; i += count) mine.push_back(i);
  return mine;
}

}  // namespace zermelo::plan
