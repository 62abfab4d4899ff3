// CLI11's own errors (an unknown flag, a missing value, a failed check) as one line in the form of
// the client's other errors, "zermelo: plan: unknown flag --forcast (did you mean --forecast?)",
// the suggestion taken from the names the command line actually has.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

namespace zermelo::client {

// Every flag `command` takes, as typed ("--forecast", "-o"), and the names of its subcommands.
std::vector<std::string> FlagNames(const CLI::App& command);
std::vector<std::string> CommandNames(const CLI::App& app);

// The name in `names` closest to `typed` by edit distance (insertions, deletions, substitutions
// and swaps of neighbours), if it is close enough to be a typo: at most 2 edits, and fewer than
// half of `typed`'s characters. Ties go to the first name.
std::optional<std::string> NearestName(std::string_view typed,
                                       const std::vector<std::string>& names);

// The one line (without the trailing newline) that reports `error`, thrown by `app.parse`.
// Text the user typed is shown escaped (client/shown_text.h).
std::string ParseErrorLine(const CLI::App& app, const CLI::ParseError& error);

}  // namespace zermelo::client
