// Plain-text tables for the benchmark programs: fixed-width columns, one line per row.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace zermelo::bench {

// `value` with `digits` decimals (core::FormatFixed), or "-" for NaN: a table's empty cell.
std::string Fixed(double value, int digits);
// `value` in scientific notation (with a + for positives when `sign`), or "-" for NaN.
std::string Sci(double value, int digits, bool sign = false);

struct TextColumn {
  std::string header;
  int width;
  std::function<std::string(std::size_t)> cell;  // the text of row r
  bool left = false;
};

// A blank line, the title, the headers, then `rows` lines.
void PrintTextTable(std::string_view title, const std::vector<TextColumn>& columns,
                    std::size_t rows);

}  // namespace zermelo::bench
