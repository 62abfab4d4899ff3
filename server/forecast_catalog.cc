#include "server/forecast_catalog.h"

#include <algorithm>
#include <mutex>
#include <set>
#include <system_error>
#include <utility>

#include <spdlog/spdlog.h>

#include "core/common/safe_text.h"

namespace zermelo::server {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kExtension = ".nc";
constexpr std::size_t kMaxNameBytes = 255;

bool HasExtension(std::string_view name) {
  return name.size() > kExtension.size() && name.ends_with(kExtension);
}

// True when `path` lies inside `dir` (both canonical).
bool IsInside(const fs::path& path, const fs::path& dir) {
  const fs::path relative = path.lexically_relative(dir);
  if (relative.empty()) return false;
  const std::string first = relative.begin()->string();
  return first != ".." && first != ".";
}

}  // namespace

core::Status ValidateForecastName(std::string_view name, std::string_view field) {
  const std::string prefix = std::string(field) + ": ";
  if (name.empty()) return core::InvalidArgument(prefix + "a forecast name must not be empty");
  if (name.size() > kMaxNameBytes) {
    return core::InvalidArgument(prefix + "a forecast name must be at most 255 bytes (got " +
                                 std::to_string(name.size()) + ")");
  }
  if (name.find('\0') != std::string_view::npos) {
    return core::InvalidArgument(prefix + "a forecast name must not hold a NUL character");
  }
  const std::string quoted = core::QuoteText(name);
  if (!core::IsValidUtf8(name)) {
    return core::InvalidArgument(prefix + "forecast " + quoted + " is not valid UTF-8");
  }
  if (name.find('/') != std::string_view::npos || name.find('\\') != std::string_view::npos) {
    return core::InvalidArgument(prefix + "forecast " + quoted +
                                 " is a path: name a file of the forecast directory by its id "
                                 "or file name, without '/' or '\\'");
  }
  if (name == "." || name == "..") {
    return core::InvalidArgument(prefix + "forecast " + quoted + " is not a file name");
  }
  if (name.front() == '.') {
    return core::InvalidArgument(prefix + "forecast " + quoted + " must not start with '.'");
  }
  return core::OkStatus();
}

core::Result<ForecastCatalog> ForecastCatalog::Scan(const fs::path& dir) {
  const std::string quoted = "'" + dir.string() + "'";
  if (dir.empty()) return core::InvalidArgument("forecast_dir: must not be empty");
  std::error_code error;
  const fs::file_status status = fs::status(dir, error);
  if (!fs::exists(status)) {
    return core::NotFound("forecast_dir: " + quoted + " does not exist");
  }
  if (!fs::is_directory(status)) {
    return core::InvalidArgument("forecast_dir: " + quoted + " is not a directory");
  }
  fs::path canonical = fs::canonical(dir, error);
  if (error) {
    return core::InvalidArgument("forecast_dir: " + quoted + " cannot be resolved (" +
                                 error.message() + ")");
  }
  const fs::directory_iterator probe(canonical, error);
  if (error) {
    return core::InvalidArgument("forecast_dir: " + quoted + " cannot be read (" + error.message() +
                                 ")");
  }
  return ForecastCatalog(std::move(canonical));
}

bool ForecastCatalog::WarnedNames::Add(const std::string& name) {
  const std::lock_guard lock(mutex);
  return names.insert(name).second;
}

core::Result<CatalogEntry> ForecastCatalog::Check(const std::string& file_name,
                                                  std::string_view field) const {
  const std::string name_quoted =
      core::QuoteText(file_name.substr(0, file_name.size() - kExtension.size()));
  const core::Status not_found = core::NotFound(std::string(field) + ": no forecast " +
                                                name_quoted + " in the forecast directory");
  if (!configured()) {
    return core::NotFound(std::string(field) + ": no forecast " + name_quoted +
                          " (the server has no forecast directory)");
  }
  std::error_code error;
  const fs::path path = directory_ / file_name;
  if (!fs::is_regular_file(fs::status(path, error))) return not_found;  // follows symlinks
  fs::path canonical = fs::canonical(path, error);
  if (error) return not_found;
  if (!IsInside(canonical, directory_)) {
    return core::InvalidArgument(std::string(field) + ": forecast " + name_quoted +
                                 " lies outside the forecast directory");
  }
  return CatalogEntry{file_name.substr(0, file_name.size() - kExtension.size()), file_name,
                      std::move(canonical), directory_ / file_name};
}

core::Result<CatalogEntry> ForecastCatalog::Resolve(std::string_view name,
                                                    std::string_view field) const {
  if (core::Status valid = ValidateForecastName(name, field); !valid.ok()) return valid;
  std::string file_name(name);
  if (!HasExtension(file_name)) file_name += kExtension;
  return Check(file_name, field);
}

std::vector<CatalogEntry> ForecastCatalog::List() const {
  std::vector<CatalogEntry> entries;
  if (!configured()) return entries;
  std::error_code error;
  for (fs::directory_iterator it(directory_, error), end; !error && it != end;
       it.increment(error)) {
    const std::string file_name = it->path().filename().string();
    if (!HasExtension(file_name)) continue;
    // Ids go into protobuf strings, which must be UTF-8: one such name would fail the whole
    // listing for every client. Said once per name, escaped (it may hold control characters).
    if (!core::IsValidUtf8(file_name)) {
      if (warned_->Add(file_name)) {
        spdlog::warn("forecast directory: skipping {}: its name is not valid UTF-8",
                     core::QuoteText(file_name));
      }
      continue;
    }
    if (!ValidateForecastName(file_name, "file").ok()) continue;
    core::Result<CatalogEntry> entry = Check(file_name, "file");
    if (entry.ok()) entries.push_back(std::move(entry).value());
  }
  std::sort(entries.begin(), entries.end(),
            [](const CatalogEntry& a, const CatalogEntry& b) { return a.id < b.id; });
  return entries;
}

}  // namespace zermelo::server
