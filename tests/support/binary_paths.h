// The real programs tests run, as built in this tree. Their paths are compiled into
// binary_paths.cc alone, as test_paths.cc holds the data folders.
#pragma once

#include <string>

namespace zermelo::test_paths {

std::string ServerBinary();  // zermelo-server
std::string ClientBinary();  // zermelo

}  // namespace zermelo::test_paths
