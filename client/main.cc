// zermelo: the pilot's command-line client of the Zermelo planning server. Exit codes are listed
// in client/exit_codes.h and in `zermelo --help`.
#include <iostream>
#include <string>
#include <vector>

#include <unistd.h>

#include "client/commands.h"

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  return zermelo::client::RunZermelo(args, std::cout, std::cerr, isatty(STDERR_FILENO) == 1);
}
