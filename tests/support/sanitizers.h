// Whether this test binary is built with AddressSanitizer (the asan preset). Sanitized code at
// -O0 runs 10 to 30 times slower than the ci build's, so a test whose property holds at any
// resolution runs on a coarser graph there: it proves the same property in a fraction of the time,
// and the test's verdict never depends on how fast the machine is.
#pragma once

namespace zermelo::test_support {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif
#else
inline constexpr bool kSanitized = false;
#endif

// `spacing` in the ci build; `factor` times coarser under the sanitizers.
constexpr double SanitizerSpacing(double spacing, double factor = 2.0) {
  return kSanitized ? spacing * factor : spacing;
}

}  // namespace zermelo::test_support
