// What the fuzz targets share: a property check that stops the run with a message libFuzzer
// keeps beside the crashing input, and the input as text.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace zermelo::fuzz {

// Aborts (libFuzzer then saves the input as crash-*) when a property does not hold: a finding
// is an input, the property it breaks and the stack, not only a crash.
[[noreturn]] inline void PropertyFailed(const char* property, const char* file, int line,
                                        std::string_view detail) {
  std::fprintf(stderr, "%s:%d: property does not hold: %s\n  %.*s\n", file, line, property,
               static_cast<int>(detail.size() > 2000 ? 2000 : detail.size()), detail.data());
  std::abort();
}

inline std::string_view AsText(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};  // NOLINT(*-reinterpret-cast)
}

}  // namespace zermelo::fuzz

// FUZZ_CHECK(condition, detail): `detail` is a std::string_view-convertible explanation.
#define FUZZ_CHECK(condition, detail)                                                            \
  do {                                                                                           \
    if (!(condition)) ::zermelo::fuzz::PropertyFailed(#condition, __FILE__, __LINE__, (detail)); \
  } while (false)
