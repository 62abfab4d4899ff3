// The `zermelo` command line as a function, so tests can run it whole against a fake server:
// parses `args` (without the program name), makes the calls, prints to `out` (results) and `err`
// (progress, samples, errors) and returns the exit code (client/exit_codes.h).
#pragma once

#include <istream>
#include <ostream>
#include <string>
#include <vector>

namespace zermelo::client {

// `err_is_terminal`: redraw the progress bar in place with '\r' (else a line per stage). `in` is
// what "--goals-file -" reads (std::cin in the first form).
int RunZermelo(const std::vector<std::string>& args, std::ostream& out, std::ostream& err,
               bool err_is_terminal);
int RunZermelo(const std::vector<std::string>& args, std::istream& in, std::ostream& out,
               std::ostream& err, bool err_is_terminal);

}  // namespace zermelo::client
