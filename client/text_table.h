// Plain-text tables for the terminal: columns padded to their widest cell, two spaces apart.
#pragma once

#include <string>
#include <vector>

namespace zermelo::client {

// The header, a rule of dashes, then the rows; every line ends in '\n'. Each cell is Shown()
// (shown_text.h), so that a cell from the server cannot split its row. Cells of columns
// marked in `right_aligned` (by index) are right-aligned (numbers), the rest left-aligned.
std::string FormatTable(const std::vector<std::string>& header,
                        const std::vector<std::vector<std::string>>& rows,
                        const std::vector<bool>& right_aligned = {});

}  // namespace zermelo::client
