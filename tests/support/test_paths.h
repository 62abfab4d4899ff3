// Where tests and benchmarks find their data: the shared forecasts and goto files beside the
// repository, the netCDF files the build makes from tests/data/*.cdl, and the repository's own
// folders. The absolute paths are compiled into test_paths.cc alone, so that every other test
// source compiles to the same object in any clone (and ccache hits across clones).
#pragma once

#include <string>

namespace zermelo::test_paths {

// ../shared/data beside the repository (ocean/, slocum/), without a trailing slash.
std::string SharedDataDir();
// The .nc files the build makes from tests/data/*.cdl (build/PRESET/tests/data).
std::string TestNcDir();
// tests/data in the source tree (the .cdl sources).
std::string TestCdlDir();
// deploy/ in the source tree.
std::string DeployDir();
// The repository's root (tests that read its sources).
std::string SourceDir();

}  // namespace zermelo::test_paths
