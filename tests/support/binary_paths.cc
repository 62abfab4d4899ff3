#include "tests/support/binary_paths.h"

namespace zermelo::test_paths {

std::string ServerBinary() {
  return ZERMELO_SERVER_BIN;
}
std::string ClientBinary() {
  return ZERMELO_CLIENT_BIN;
}

}  // namespace zermelo::test_paths
