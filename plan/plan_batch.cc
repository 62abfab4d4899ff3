#include "plan/plan_batch.h"

#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/common/safe_text.h"
#include "plan/exit_codes.h"
#include "plan/missions_file.h"
#include "plan/plan_command.h"

namespace zermelo::plan {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMaxShards = 100000;
constexpr std::uintmax_t kMaxMissionsFileBytes = 64U << 20U;

// The error line zermelo-plan printed, without its program prefix and newline.
std::string ErrorLine(const std::string& err) {
  std::string line = err.substr(0, err.find('\n'));
  constexpr std::string_view kPrefix = "zermelo-plan: ";
  if (line.rfind(kPrefix, 0) == 0) line.erase(0, kPrefix.size());
  return line;
}

// The mission's result file: its zermelo-plan run's exit code, JSON plan and error line.
nlohmann::ordered_json PlanOne(const PlannedMission& mission, const BatchFlags& flags) {
  std::vector<std::string> args = mission.args;
  args.emplace_back("--json");
  std::istringstream no_input;  // a batch reads no standard input ("--goals-file -")
  std::ostringstream out;
  std::ostringstream err;
  const int exit_code = RunPlanCommand(args, no_input, out, err, /*err_is_terminal=*/false);
  nlohmann::ordered_json result;
  result["id"] = mission.id;
  result["shard_index"] = flags.shard_index;
  result["shard_count"] = flags.shard_count;
  result["exit_code"] = exit_code;
  const nlohmann::ordered_json plan =
      nlohmann::ordered_json::parse(out.str(), nullptr, /*allow_exceptions=*/false);
  result["plan"] = plan.is_discarded() ? nlohmann::ordered_json() : plan;
  result["error"] =
      err.str().empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(ErrorLine(err.str()));
  return result;
}

// Writes `text` to `path` through a temporary file and a rename.
bool WriteAtomically(const fs::path& path, const std::string& text) {
  const fs::path temporary = path.string() + ".tmp";
  {
    std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
    file << text;
    if (!file.flush()) return false;
  }
  std::error_code error;
  fs::rename(temporary, path, error);
  return !error;
}

// "OUTCOME_REACHED" -> "reached".
std::string OutcomeWord(std::string name) {
  constexpr std::string_view kPrefix = "OUTCOME_";
  if (name.starts_with(kPrefix)) name.erase(0, kPrefix.size());
  for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return name;
}

// The member `key` of `object`, or nullptr when `object` is no object or has none (json's const
// operator[] on a missing key is undefined behaviour).
const nlohmann::ordered_json* Member(const nlohmann::ordered_json* object, const char* key) {
  if (object == nullptr || !object->is_object()) return nullptr;
  const auto it = object->find(key);
  return it == object->end() ? nullptr : &*it;
}

std::string DescribeOutcome(const nlohmann::ordered_json& result) {
  // --json's document: {"result": PlanResult}, whose "outcome" sits beside its "plan", or with a
  // window {"result": DepartureResult}, whose best departure's PlanResult is its "plan".
  const nlohmann::ordered_json* found =
      Member(Member(Member(&result, "plan"), "result"), "outcome");
  if (found == nullptr) {
    found = Member(Member(Member(Member(&result, "plan"), "result"), "plan"), "outcome");
  }
  if (found != nullptr && found->is_string()) return OutcomeWord(found->get<std::string>());
  const nlohmann::ordered_json* error = Member(&result, "error");
  return "error: " + core::EscapeText(error != nullptr && error->is_string()
                                          ? error->get<std::string>()
                                          : std::string("no plan"));
}

bool ReadFile(const std::string& path, std::string& text, std::string& problem) {
  std::error_code error;
  const std::uintmax_t size = fs::file_size(path, error);
  if (error) {
    problem = "cannot read " + core::QuoteText(path) + ": " + error.message();
    return false;
  }
  if (size > kMaxMissionsFileBytes) {
    problem = core::QuoteText(path) + " is larger than 64 MiB";
    return false;
  }
  std::ifstream file(path, std::ios::binary);
  std::ostringstream buffer;
  buffer << file.rdbuf();
  if (!file) {
    problem = "cannot read " + core::QuoteText(path);
    return false;
  }
  text = buffer.str();
  return true;
}

}  // namespace

int RunBatch(const BatchFlags& flags, std::ostream& out, std::ostream& err) {
  const auto fail = [&](const std::string& message, int code) {
    err << "zermelo-plan: " << message << '\n';
    return code;
  };
  if (flags.shard_count < 1 || flags.shard_count > kMaxShards) {
    return fail("--shard-count: must be 1 to " + std::to_string(kMaxShards), kExitBadArguments);
  }
  if (flags.shard_index >= flags.shard_count) {
    return fail(
        "--shard-index: must be below --shard-count (" + std::to_string(flags.shard_count) + ")",
        kExitBadArguments);
  }
  if (flags.out_dir.empty()) return fail("--out-dir: required with --missions", kExitBadArguments);
  std::string text;
  std::string problem;
  if (!ReadFile(flags.missions_file, text, problem)) {
    return fail("--missions: " + problem, kExitBadArguments);
  }
  const core::Result<std::vector<PlannedMission>> missions = ParseMissionsFile(text, flags.out_dir);
  if (!missions.ok()) return fail("--missions: " + missions.status().message(), kExitBadArguments);
  std::error_code error;
  fs::create_directories(flags.out_dir, error);
  if (error) {
    return fail(
        "--out-dir: cannot create " + core::QuoteText(flags.out_dir) + ": " + error.message(),
        kExitError);
  }
  int exit_code = kExitReached;
  const std::vector<std::size_t> mine =
      ShardMissions(missions->size(), flags.shard_index, flags.shard_count);
  for (const std::size_t index : mine) {
    const PlannedMission& mission = (*missions)[index];
    const fs::path path = fs::path(flags.out_dir) / (mission.id + ".json");
    if (flags.resume && fs::exists(path)) {
      out << mission.id << ": kept " << path.string() << '\n';
      continue;
    }
    const nlohmann::ordered_json result = PlanOne(mission, flags);
    const int mission_exit = result["exit_code"].get<int>();
    if (!WriteAtomically(path, result.dump(2) + "\n")) {
      err << "zermelo-plan: cannot write " << core::QuoteText(path.string()) << '\n';
      exit_code = kExitError;
      continue;
    }
    out << mission.id << ": " << DescribeOutcome(result) << " (exit " << mission_exit << ") -> "
        << path.string() << '\n';
    if (mission_exit == kExitBadArguments && exit_code == kExitReached) {
      exit_code = kExitBadArguments;
    } else if (mission_exit == kExitError) {
      exit_code = kExitError;
    }
  }
  out << "shard " << flags.shard_index << " of " << flags.shard_count << ": " << mine.size()
      << " of " << missions->size() << " missions\n";
  return exit_code;
}

}  // namespace zermelo::plan
