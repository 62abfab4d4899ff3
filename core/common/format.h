// Numbers as text, the one place each form is written (core, the CLI and the benchmarks share it).
// Pure functions, safe from any thread.
#pragma once

#include <string>

namespace zermelo::core {

// Numbers in messages: the shortest text that reads back as the same double ("0.4", not
// "0.400000"), so errors quote the user's values as they typed them.
std::string FormatNumber(double value);

// printf's "%.*f": `decimals` digits after the point ("0.30", "-4", "nan", "inf"), for numbers
// people read in tables and plan files. `decimals` is clamped to 0..100.
std::string FormatFixed(double value, int decimals);

}  // namespace zermelo::core
