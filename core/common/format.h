// Numbers in messages: the shortest text that reads back as the same double ("0.4", not
// "0.400000"), so errors quote the user's values as they typed them.
#pragma once

#include <string>

namespace zermelo::core {

std::string FormatNumber(double value);

}  // namespace zermelo::core
