#include "client/completion.h"

#include <vector>

#include "client/exit_codes.h"
#include "client/parse_errors.h"

namespace zermelo::client {
namespace {

std::string Joined(const std::vector<std::string>& words) {
  std::string text;
  for (const std::string& word : words) text += (text.empty() ? "" : " ") + word;
  return text;
}

// The subcommands that take flags (CLI11's names are plain words: safe inside quotes).
std::vector<const CLI::App*> Commands(const CLI::App& app) {
  return app.get_subcommands([](const CLI::App*) { return true; });
}

// The subcommands as a shell pattern: forecasts|load|plan.
std::string Alternatives(const CLI::App& app) {
  std::string pattern;
  for (const std::string& command : CommandNames(app)) {
    pattern += (pattern.empty() ? "" : "|") + command;
  }
  return pattern;
}

std::string Bash(const CLI::App& app) {
  const std::string& name = app.get_name();
  const std::string function = "_" + name;
  std::string script = "# bash completion for " + name + ": source it, or put it in\n" +
                       "# ~/.local/share/bash-completion/completions/" + name + "\n";
  script += function + "() {\n";
  script += "  local cur=${COMP_WORDS[COMP_CWORD]} command=\"\" i\n";
  script += "  for ((i = 1; i < COMP_CWORD; i++)); do\n";
  script += "    case ${COMP_WORDS[i]} in\n";
  script += "      " + Alternatives(app) + ") command=${COMP_WORDS[i]}; break ;;\n";
  script += "    esac\n  done\n  local words\n  case $command in\n";
  for (const CLI::App* command : Commands(app)) {
    script += "    " + command->get_name() + ") words=\"" + Joined(FlagNames(*command)) + "\" ;;\n";
  }
  script +=
      "    *) words=\"" + Joined(CommandNames(app)) + " " + Joined(FlagNames(app)) + "\" ;;\n";
  script += "  esac\n";
  script += "  mapfile -t COMPREPLY < <(compgen -W \"$words\" -- \"$cur\")\n}\n";
  script += "complete -o default -F " + function + " " + name + "\n";
  return script;
}

std::string Zsh(const CLI::App& app) {
  const std::string& name = app.get_name();
  std::string script = "#compdef " + name + "\n# zsh completion for " + name +
                       ": put it in a directory of $fpath as _" + name + "\n";
  script += "_" + name + "() {\n";
  script += "  local command=${words[(r)(" + Alternatives(app) + ")]}\n";
  script += "  case $command in\n";
  for (const CLI::App* command : Commands(app)) {
    script +=
        "    " + command->get_name() + ") compadd -- " + Joined(FlagNames(*command)) + " ;;\n";
  }
  script +=
      "    *) compadd -- " + Joined(CommandNames(app)) + " " + Joined(FlagNames(app)) + " ;;\n";
  script += "  esac\n}\n";
  script += "compdef _" + name + " " + name + "\n";
  return script;
}

}  // namespace

std::string CompletionScript(const CLI::App& app, const std::string& shell) {
  if (shell == "bash") return Bash(app);
  if (shell == "zsh") return Zsh(app);
  throw UsageError("completion: SHELL '" + shell + "' is not one of bash, zsh");
}

}  // namespace zermelo::client
