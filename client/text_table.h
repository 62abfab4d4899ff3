// Plain-text tables for the terminal: columns padded to their widest cell, two spaces apart; or
// the same header and rows as CSV, for `--output csv`.
#pragma once

#include <string>
#include <vector>

namespace zermelo::client {

enum class TableForm { kText, kCsv };

// kText: the header, a rule of dashes, then the rows; every line ends in '\n'. Each cell is
// Shown() (shown_text.h), so that a cell from the server cannot split its row. Cells of columns
// marked in `right_aligned` (by index) are right-aligned (numbers), the rest left-aligned.
// kCsv: the header and rows as RFC 4180 CSV (cells Shown(), then quoted where they hold a comma
// or a quote), one line each ending in '\n'.
std::string FormatTable(const std::vector<std::string>& header,
                        const std::vector<std::vector<std::string>>& rows,
                        const std::vector<bool>& right_aligned = {},
                        TableForm form = TableForm::kText);

}  // namespace zermelo::client
