// Bad input found before any planning or call: the message names the flag ("--start: latitude 95
// is outside -90..90 degrees"). Both CLIs print it as one line and exit with 2.
#pragma once

#include <stdexcept>

namespace zermelo::mission_cli {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace zermelo::mission_cli
