// Text from the server (forecast ids, descriptions, reasons, warnings, status messages) as the
// terminal gets it. A hostile or broken server must not send escape sequences to the pilot's
// terminal or split a table's row with a newline.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "core/common/safe_text.h"

namespace zermelo::client {

// Longest stretch of one server string that is shown; the rest is counted, not printed.
inline constexpr std::size_t kShownBytes = 1024;

// `text` on one line: control characters and bytes that are not UTF-8 escaped (\n, \x1b), the
// rest as it is, cut after kShownBytes.
inline std::string Shown(std::string_view text) {
  return core::EscapeText(text, kShownBytes);
}

}  // namespace zermelo::client
