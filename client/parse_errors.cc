#include "client/parse_errors.h"

#include <algorithm>
#include <cstddef>

#include "client/shown_text.h"

namespace zermelo::client {
namespace {

// Optimal string alignment distance (Damerau-Levenshtein without repeated edits of a substring).
std::size_t EditDistance(std::string_view a, std::string_view b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[a.size()][b.size()];
}

std::string Suggestion(std::string_view typed, const std::vector<std::string>& names) {
  const std::optional<std::string> nearest = NearestName(typed, names);
  return nearest ? " (did you mean " + *nearest + "?)" : "";
}

// The words `command` did not take, such as "--forcast" or "--forcast=jet".
std::string Unexpected(const CLI::App& command, const std::string& word) {
  if (word.starts_with("-")) {
    const std::string flag = word.substr(0, word.find('='));
    return "unknown flag " + Shown(flag) + Suggestion(flag, FlagNames(command));
  }
  if (command.get_parent() == nullptr) {
    return "unknown command '" + Shown(word) + "'" + Suggestion(word, CommandNames(command));
  }
  return "unexpected argument '" + Shown(word) + "'";
}

}  // namespace

std::vector<std::string> FlagNames(const CLI::App& command) {
  std::vector<std::string> names;
  for (const CLI::Option* option : command.get_options()) {
    for (const std::string& name : option->get_lnames()) names.push_back("--" + name);
    for (const std::string& name : option->get_snames()) names.push_back("-" + name);
  }
  return names;
}

std::vector<std::string> CommandNames(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* command : app.get_subcommands([](const CLI::App*) { return true; })) {
    names.push_back(command->get_name());
  }
  return names;
}

std::optional<std::string> NearestName(std::string_view typed,
                                       const std::vector<std::string>& names) {
  std::optional<std::string> best;
  std::size_t best_distance = 0;
  for (const std::string& name : names) {
    const std::size_t distance = EditDistance(typed, name);
    if (!best || distance < best_distance) {
      best = name;
      best_distance = distance;
    }
  }
  if (!best || best_distance == 0 || best_distance > 2 || 2 * best_distance >= typed.size()) {
    return std::nullopt;
  }
  return best;
}

std::string ParseErrorLine(const CLI::App& app, const CLI::ParseError& error) {
  const std::string& program = app.get_name();
  const std::vector<CLI::App*> parsed = app.get_subcommands();
  const CLI::App* command = parsed.empty() ? &app : parsed.back();
  const std::string where = program + ": " + (parsed.empty() ? "" : command->get_name() + ": ");
  // Words left over: the subcommand's first (its flags), then those before it.
  for (const CLI::App* owner : {command, &app}) {
    const std::vector<std::string> left = owner->remaining();
    if (!left.empty()) {
      return (owner == &app ? program + ": " : where) + Unexpected(*owner, left.front());
    }
  }
  if (parsed.empty() && app.get_require_subcommand_min() > 0) {
    std::string list;
    for (const std::string& name : CommandNames(app)) list += (list.empty() ? "" : ", ") + name;
    return program + ": give a command: " + list + " (see " + program + " --help)";
  }
  return where + Shown(error.what());
}

}  // namespace zermelo::client
