// Outside text made safe to echo: into a status message, a log line or a terminal. A newline in
// a forecast id must not forge a log line, an escape sequence must not reach the operator's
// terminal, a megabyte file name must not become a megabyte status, and protobuf refuses
// strings that are not UTF-8.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace zermelo::core {

// How many bytes of outside input a message quotes before it says how much it left out.
inline constexpr std::size_t kEchoBytes = 160;

// True when `text` is well-formed UTF-8 (no overlong forms, surrogates or code points past
// U+10FFFF).
bool IsValidUtf8(std::string_view text);

// `text` with every control character (C0, DEL, C1) and every byte that is not part of valid
// UTF-8 written as an escape (\n, \r, \t, \\, \xNN), cut after `max_bytes` bytes of input with
// "...(N more bytes)". Printable UTF-8 passes unchanged. The result is valid UTF-8, one line.
std::string EscapeText(std::string_view text, std::size_t max_bytes = kEchoBytes);

// EscapeText between single quotes: how a message names a value the user gave.
std::string QuoteText(std::string_view text, std::size_t max_bytes = kEchoBytes);

}  // namespace zermelo::core
