#include "client/text_table.h"

#include <algorithm>
#include <array>
#include <cstdio>

#include "client/shown_text.h"

namespace zermelo::client {
namespace {

std::string CsvLine(const std::vector<std::string>& cells) {
  std::string line;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const std::string cell = Shown(cells[c]);  // one line: no raw newline to quote
    if (c > 0) line += ',';
    if (cell.find_first_of(",\"") == std::string::npos) {
      line += cell;
      continue;
    }
    line += '"';
    for (const char ch : cell) line += ch == '"' ? std::string("\"\"") : std::string(1, ch);
    line += '"';
  }
  return line + "\n";
}

}  // namespace

std::string FormatTable(const std::vector<std::string>& header,
                        const std::vector<std::vector<std::string>>& rows,
                        const std::vector<bool>& right_aligned, TableForm form) {
  if (form == TableForm::kCsv) {
    std::string csv = CsvLine(header);
    for (const auto& row : rows) csv += CsvLine(row);
    return csv;
  }
  // Every cell on one line, whatever the server sent.
  std::vector<std::vector<std::string>> shown;
  shown.reserve(rows.size());
  for (const auto& row : rows) {
    std::vector<std::string>& cells = shown.emplace_back();
    cells.reserve(row.size());
    for (const std::string& cell : row) cells.push_back(Shown(cell));
  }
  std::vector<std::size_t> widths(header.size(), 0);
  for (std::size_t c = 0; c < header.size(); ++c) widths[c] = header[c].size();
  for (const auto& row : shown) {
    for (std::size_t c = 0; c < row.size() && c < widths.size(); ++c) {
      widths[c] = std::max(widths[c], row[c].size());
    }
  }
  const auto line = [&](const std::vector<std::string>& cells) {
    std::string text;
    for (std::size_t c = 0; c < widths.size(); ++c) {
      const std::string cell = c < cells.size() ? cells[c] : "";
      const std::string pad(widths[c] - std::min(widths[c], cell.size()), ' ');
      const bool right = c < right_aligned.size() && right_aligned[c];
      text += (c == 0 ? "" : "  ") + (right ? pad + cell : cell + pad);
    }
    while (!text.empty() && text.back() == ' ') text.pop_back();
    return text + "\n";
  };
  std::string table = line(header);
  std::size_t rule = 0;
  for (const std::size_t width : widths) rule += width + 2;
  table += std::string(rule > 2 ? rule - 2 : 0, '-') + "\n";
  for (const auto& row : shown) table += line(row);
  return table;
}

}  // namespace zermelo::client
