// The real forecast files in ../shared/data/ocean, for tests: their folder, the build-time test
// files, and a timed read that says when the folder is absent so the caller can skip.
#pragma once

#include <chrono>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/test_paths.h"

namespace zermelo::core::test_util {

inline const std::string kOceanDir = test_paths::SharedDataDir() + "/ocean/";
inline const std::string kTestNcDir = test_paths::TestNcDir() + "/";

// Reads `name` from kOceanDir with `read` and prints its size and load time; nullopt when the
// file is absent (the caller skips).
template <typename Read>
auto ReadOceanFile(const std::string& name, Read read) -> std::optional<decltype(read(name))> {
  if (!std::filesystem::exists(kOceanDir + name)) return std::nullopt;
  const auto start = std::chrono::steady_clock::now();
  auto data = read(kOceanDir + name);
  const std::chrono::duration<double, std::milli> elapsed =
      std::chrono::steady_clock::now() - start;
  if (data.ok()) {
    std::cout << name << ": " << data->BytesHeld() << " bytes held, loaded in " << elapsed.count()
              << " ms\n";
  }
  return data;
}

}  // namespace zermelo::core::test_util

#define SKIP_WITHOUT_OCEAN_DATA(loaded)                                                        \
  if (!(loaded)) {                                                                             \
    GTEST_SKIP() << "shared ocean data not found at " << ::zermelo::core::test_util::kOceanDir \
                 << " (see DESIGN.md)";                                                        \
  }
