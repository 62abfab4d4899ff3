#include "tests/bench/text_table.h"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "core/common/format.h"

namespace zermelo::bench {

std::string Fixed(double value, int digits) {
  return std::isnan(value) ? "-" : core::FormatFixed(value, digits);
}

std::string Sci(double value, int digits, bool sign) {
  if (std::isnan(value)) return "-";
  std::ostringstream out;
  if (sign) out << std::showpos;
  out << std::scientific << std::setprecision(digits) << value;
  return out.str();
}

void PrintTextTable(std::string_view title, const std::vector<TextColumn>& columns,
                    std::size_t rows) {
  const auto print_line = [&](const std::function<std::string(const TextColumn&)>& text) {
    for (std::size_t i = 0; i < columns.size(); ++i) {
      std::cout << (i == 0 ? "" : " ") << (columns[i].left ? std::left : std::right)
                << std::setw(columns[i].width) << text(columns[i]);
    }
    std::cout << std::right << '\n';
  };
  std::cout << '\n' << title << '\n';
  print_line([](const TextColumn& c) { return c.header; });
  for (std::size_t row = 0; row < rows; ++row) {
    print_line([&](const TextColumn& c) { return c.cell(row); });
  }
}

}  // namespace zermelo::bench
