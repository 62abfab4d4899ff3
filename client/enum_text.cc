#include "client/enum_text.h"

#include <cctype>
#include <string_view>

namespace zermelo::client {
namespace {

// "TERMINATION_ITERATION_CAP" -> "iteration-cap": the enum's prefix off, lower-case, dashes.
std::string ShortName(std::string_view proto_name) {
  const std::size_t prefix = proto_name.find('_');
  if (proto_name.empty() || prefix == std::string_view::npos) return "unknown";
  std::string text;
  for (const char c : proto_name.substr(prefix + 1)) {
    text += c == '_' ? '-' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return text;
}

}  // namespace

// The generated descriptors are the name table; Outcome_Name is empty for a value it lacks.
std::string OutcomeText(v1::Outcome outcome) {
  return ShortName(v1::Outcome_Name(outcome));
}

std::string TerminationText(v1::Termination termination) {
  return ShortName(v1::Termination_Name(termination));
}

std::string StageText(v1::Stage stage) {
  return ShortName(v1::Stage_Name(stage));
}

}  // namespace zermelo::client
