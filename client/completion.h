// `zermelo completion bash|zsh`: a shell completion script made from the App itself, so that it
// offers exactly the subcommands and flags the parser takes (no list kept by hand).
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace zermelo::client {

// The script for `shell` ("bash" or "zsh") completing `app`'s subcommands, then each
// subcommand's flags (and the flags before a subcommand). UsageError naming SHELL for another.
std::string CompletionScript(const CLI::App& app, const std::string& shell);

}  // namespace zermelo::client
