// The readers' last line of defence against a header that asks for more memory than there is.
// Internal to core/forecast.
#pragma once

#include <new>
#include <string>

#include "core/common/status.h"

namespace zermelo::core {

// `read()`, with an allocation failure turned into RESOURCE_EXHAUSTED naming `name`: the size
// check bounds what a header can ask for; what is left is the machine itself.
template <typename Read>
auto ReadGuarded(const std::string& name, Read&& read) -> decltype(read()) {
  try {
    return read();
  } catch (const std::bad_alloc&) {
    return ResourceExhausted(name + ": out of memory while reading the forecast");
  }
}

}  // namespace zermelo::core
