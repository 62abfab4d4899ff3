// RETURN_IF_ERROR and ASSIGN_OR_RETURN: error plumbing in one line (Abseil's idiom, STYLE.md 7b).
//
//   RETURN_IF_ERROR(options.Validate());            // returns the Status if it is not OK
//   ASSIGN_OR_RETURN(NcFile file, NcFile::Open(p));  // returns the error, or moves the value in
//
// Each evaluates its expression exactly once. They return from the enclosing function, whose
// return type must be constructible from a Status (Status or any Result<T>). RETURN_IF_ERROR takes
// a Status or a Result<T> (whose value it drops). ASSIGN_OR_RETURN's left side is a declaration
// ("auto x", "const T x") or an existing variable; its expression may contain commas. Separate
// header from status.h so that code which does not use them does not see the macros.
#pragma once

#include <utility>

#include "core/common/status.h"

namespace zermelo::core::status_internal {

inline const Status& StatusOf(const Status& status) {
  return status;
}
template <typename T>
const Status& StatusOf(const Result<T>& result) {
  return result.status();
}

}  // namespace zermelo::core::status_internal

#define ZERMELO_STATUS_CONCAT_INNER(a, b) a##b
#define ZERMELO_STATUS_CONCAT(a, b) ZERMELO_STATUS_CONCAT_INNER(a, b)

// The temporary is bound to a reference first, so that a Result's value is not copied.
#define RETURN_IF_ERROR(...)                                             \
  do {                                                                   \
    const auto& zermelo_checked_ = (__VA_ARGS__);                        \
    if (!zermelo_checked_.ok()) {                                        \
      return ::zermelo::core::Status(                                    \
          ::zermelo::core::status_internal::StatusOf(zermelo_checked_)); \
    }                                                                    \
  } while (false)

#define ZERMELO_ASSIGN_OR_RETURN_IMPL(result, lhs, ...) \
  auto result = (__VA_ARGS__);                          \
  if (!result.ok()) return result.status();             \
  lhs = std::move(result).value()  // NOLINT(bugprone-macro-parentheses): lhs may declare

// __LINE__ names the temporary (standard C++; __COUNTER__ is an extension clang warns about under
// -Wpedantic): two on one line would not compile, never silently share it.
#define ASSIGN_OR_RETURN(lhs, ...) \
  ZERMELO_ASSIGN_OR_RETURN_IMPL(ZERMELO_STATUS_CONCAT(zermelo_result_, __LINE__), lhs, __VA_ARGS__)
