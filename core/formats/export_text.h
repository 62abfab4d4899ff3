// Small pieces of text the plan writers share, so the formats name and round things alike.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace zermelo::core {

// "WP00" for the start, "WP01", ...: the names of plan waypoints in KML, GPX and targets.
std::string WaypointName(std::size_t index);

// `text` with newlines and carriage returns turned into spaces, for one-line comments.
std::string OneLine(std::string_view text);

// Escapes & < > " ' as entities and replaces the control characters XML 1.0 forbids (all below
// 0x20 but tab, newline and carriage return) with '?', so any field name or warning yields
// well-formed XML. Bytes from 0x80 up pass through unchanged (UTF-8).
std::string XmlEscape(std::string_view text);

}  // namespace zermelo::core
