// ForecastCatalog: the forecast files a server may load, all inside one configured directory.
//
// Requests name a forecast by id ("wa_RTOFS_global") or file name ("wa_RTOFS_global.nc"), never
// by path: a name is a single file name with no separators, "." or "..", or leading dot, and the
// file it names is re-checked at every Resolve, so a symlink that points out of the directory is
// refused and files dropped into the directory after start are found.
#pragma once

#include <filesystem>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/status.h"

namespace zermelo::server {

struct CatalogEntry {
  std::string id;              // the file name without ".nc"
  std::string file_name;       // inside the forecast directory, e.g. "wa_RTOFS_global.nc"
  std::filesystem::path path;  // canonical path of the file (inside the canonical directory)
  // directory / file_name: a symlink stays one, so stat(2) through it sees a retargeted link
  // ("latest.nc" pointed at the new cycle) as a new file. Empty: use `path`.
  std::filesystem::path listed{};
};

// Copyable and immutable after Scan; thread-safe (every call reads the directory afresh).
class ForecastCatalog {
 public:
  // Scans dir (not recursively) for regular files ending ".nc" (id = name without ".nc").
  // NOT_FOUND naming `forecast_dir` when dir is missing; INVALID_ARGUMENT naming it when dir is
  // not a directory or cannot be read.
  static core::Result<ForecastCatalog> Scan(const std::filesystem::path& dir);

  ForecastCatalog() = default;  // empty: no directory configured

  // `name` is an id or a file name. INVALID_ARGUMENT naming `field` (e.g. "id" or
  // "mission.forecast_id") when name is empty, holds '/', '\\' or a NUL, is "." or "..", starts
  // with '.', is not valid UTF-8, or is longer than 255 bytes; NOT_FOUND ("no forecast 'x' in the
  // forecast directory") when the directory holds no such regular file (or none is configured);
  // INVALID_ARGUMENT when the file resolves (through a symlink) to outside the directory.
  core::Result<CatalogEntry> Resolve(std::string_view name, std::string_view field) const;

  // The loadable files by id, rescanned on each call (files Resolve would refuse are left out;
  // a name that is not valid UTF-8 is also logged, once, as a warning).
  std::vector<CatalogEntry> List() const;

  bool configured() const { return !directory_.empty(); }
  // The canonical directory; empty when not configured.
  const std::filesystem::path& directory() const { return directory_; }

 private:
  // The names List skipped and logged, shared by the copies of a catalog (logged once each).
  struct WarnedNames {
    std::mutex mutex;
    std::set<std::string> names;
    bool Add(const std::string& name);  // true the first time
  };

  explicit ForecastCatalog(std::filesystem::path directory) : directory_(std::move(directory)) {}

  // The entry for file_name when it is a regular file inside the directory.
  core::Result<CatalogEntry> Check(const std::string& file_name, std::string_view field) const;

  std::filesystem::path directory_;
  std::shared_ptr<WarnedNames> warned_ = std::make_shared<WarnedNames>();
};

// INVALID_ARGUMENT naming `field` when `name` cannot name a file in the forecast directory (the
// rules of Resolve); OK otherwise. Touches no file.
core::Status ValidateForecastName(std::string_view name, std::string_view field);

}  // namespace zermelo::server
