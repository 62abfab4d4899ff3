#include "test_paths.h"

namespace zermelo::test_paths {

std::string SharedDataDir() {
  return ZERMELO_SHARED_DATA_DIR;
}
std::string TestNcDir() {
  return ZERMELO_TEST_NC_DIR;
}
std::string TestCdlDir() {
  return ZERMELO_TEST_CDL_DIR;
}
std::string DeployDir() {
  return ZERMELO_DEPLOY_DIR;
}
std::string SourceDir() {
  return ZERMELO_SOURCE_DIR;
}

}  // namespace zermelo::test_paths
