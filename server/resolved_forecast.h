// What a request's forecast_id resolves to: a gridded forecast held by the cache, or one of the
// server's built-in analytic fields.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/field/current_field.h"
#include "server/forecast_cache.h"

namespace zermelo::server {

// A field built into the server, in its own dimensionless frame (the meandering jet).
struct BuiltinField {
  std::string id;           // "jet"
  std::string description;  // one line for people
  std::shared_ptr<const core::CurrentField> field;
};

struct ResolvedForecast {
  std::string id;
  std::shared_ptr<const CachedForecast> gridded;  // set for files: holding it pins the cache entry
  const BuiltinField* builtin = nullptr;          // set for built-ins (owned by the service)
  // For files: whether this call read the file or shared a read under way (the load time then
  // belongs in a LoadForecast answer), and what the cache evicted to make room.
  bool loaded_now = false;
  std::vector<std::string> evicted;

  bool analytic() const { return builtin != nullptr; }
};

}  // namespace zermelo::server
