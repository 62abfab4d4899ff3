#include "core/common/safe_text.h"

#include <array>
#include <cstdint>

namespace zermelo::core {
namespace {

// The length of the well-formed UTF-8 sequence at the start of `text`, or 0 when there is none.
std::size_t Utf8SequenceLength(std::string_view text) {
  const auto byte = [&](std::size_t i) { return static_cast<std::uint8_t>(text[i]); };
  const std::uint8_t lead = byte(0);
  if (lead < 0x80) return 1;
  std::size_t length = 0;
  std::uint8_t low = 0x80;
  std::uint8_t high = 0xBF;
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    if (lead == 0xE0) low = 0xA0;   // overlong
    if (lead == 0xED) high = 0x9F;  // surrogates
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    if (lead == 0xF0) low = 0x90;   // overlong
    if (lead == 0xF4) high = 0x8F;  // past U+10FFFF
  } else {
    return 0;
  }
  if (text.size() < length) return 0;
  if (byte(1) < low || byte(1) > high) return 0;
  for (std::size_t i = 2; i < length; ++i) {
    if (byte(i) < 0x80 || byte(i) > 0xBF) return 0;
  }
  return length;
}

void AppendHexEscape(std::string& out, std::uint8_t value) {
  static constexpr std::array<char, 16> kDigits = {'0', '1', '2', '3', '4', '5', '6', '7',
                                                   '8', '9', 'a', 'b', 'c', 'd', 'e', 'f'};
  out += "\\x";
  out += kDigits.at(value >> 4U);
  out += kDigits.at(value & 0xFU);
}

}  // namespace

bool IsValidUtf8(std::string_view text) {
  while (!text.empty()) {
    const std::size_t length = Utf8SequenceLength(text);
    if (length == 0) return false;
    text.remove_prefix(length);
  }
  return true;
}

std::string EscapeText(std::string_view text, std::size_t max_bytes) {
  std::string out;
  std::size_t used = 0;
  while (used < text.size() && used < max_bytes) {
    const std::string_view rest = text.substr(used);
    const std::size_t length = Utf8SequenceLength(rest);
    const auto lead = static_cast<std::uint8_t>(rest[0]);
    if (length == 0) {
      AppendHexEscape(out, lead);
      used += 1;
      continue;
    }
    if (length == 1) {
      switch (lead) {
        case '\n':
          out += "\\n";
          break;
        case '\r':
          out += "\\r";
          break;
        case '\t':
          out += "\\t";
          break;
        case '\\':
          out += "\\\\";
          break;
        default:
          if (lead < 0x20 || lead == 0x7F) {
            AppendHexEscape(out, lead);
          } else {
            out += static_cast<char>(lead);
          }
      }
    } else if (length == 2 && lead == 0xC2 && static_cast<std::uint8_t>(rest[1]) < 0xA0) {
      // C1 controls (U+0080..U+009F): CSI (U+009B) starts a terminal escape sequence.
      AppendHexEscape(out, lead);
      AppendHexEscape(out, static_cast<std::uint8_t>(rest[1]));
    } else {
      out.append(rest.substr(0, length));
    }
    used += length;
  }
  if (used < text.size()) {
    out += "...(" + std::to_string(text.size() - used) + " more bytes)";
  }
  return out;
}

std::string QuoteText(std::string_view text, std::size_t max_bytes) {
  return "'" + EscapeText(text, max_bytes) + "'";
}

}  // namespace zermelo::core
