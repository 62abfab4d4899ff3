#include "server/forecast_cache.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <exception>
#include <utility>
#include <variant>

namespace zermelo::server {

std::string DescribeBytes(std::size_t bytes) {
  static constexpr std::array<const char*, 5> kUnits = {"B", "KiB", "MiB", "GiB", "TiB"};
  auto value = static_cast<double>(bytes);
  std::size_t unit = 0;
  while (value >= 1024.0 && unit + 1 < kUnits.size()) {
    value /= 1024.0;
    ++unit;
  }
  std::array<char, 32> text{};
  std::snprintf(text.data(), text.size(), unit == 0 ? "%.0f %s" : "%.1f %s", value,
                kUnits.at(unit));
  return std::string(text.data()) + " (" + std::to_string(bytes) + " bytes)";
}

namespace {

const std::filesystem::path& WatchPath(const CatalogEntry& entry) {
  return entry.listed.empty() ? entry.path : entry.listed;
}

// Whether `forecast` is the version `now` of its file (an unknown version always is, and so is
// any when the file is gone: stat failed).
bool SameVersion(const CachedForecast& forecast, const std::optional<core::FileIdentity>& now) {
  return !forecast.file || !now || forecast.file == now;
}

}  // namespace

bool ForecastCache::Servable(const Entry& entry, const std::optional<core::FileIdentity>& now) {
  return SameVersion(*entry.forecast, now) || (entry.refused && entry.refused == now);
}

bool FileUnchanged(const CachedForecast& forecast) {
  return SameVersion(forecast, core::IdentifyFile(forecast.path.string()));
}

ForecastCache::ForecastCache(std::size_t byte_limit, ForecastLoader loader, int loader_threads)
    : byte_limit_(std::max<std::size_t>(byte_limit, 1)),
      loader_(loader ? std::move(loader)
                     : ForecastLoader([limit = std::max<std::size_t>(byte_limit, 1)](
                                          const CatalogEntry& entry) {
                         // Named by file name: load errors reach clients, the server's directories
                         // must not.
                         core::ReadOptions options;
                         options.source_name = entry.file_name;
                         options.max_bytes = limit;  // refuse what can never fit, before reading it
                         return core::LoadForecast(entry.path.string(), options);
                       })),
      loaders_(std::max(loader_threads, 1)) {}

ForecastCache::~ForecastCache() = default;

core::Result<core::ForecastGrid> ForecastCache::CallLoader(const CatalogEntry& entry) {
  try {
    return loader_(entry);
  } catch (const std::exception& e) {
    return core::Internal("loading forecast '" + entry.id + "' threw: " + e.what());
  } catch (...) {
    return core::Internal("loading forecast '" + entry.id + "' threw");
  }
}

core::Result<CacheGetResult> ForecastCache::Get(const CatalogEntry& entry, bool reload) {
  // The file's version now, before the lock: a stat may be slow (NFS) and must hold up no one.
  const std::optional<core::FileIdentity> now =
      reload ? std::nullopt : core::IdentifyFile(WatchPath(entry).string());
  std::unique_lock lock(mutex_);
  if (!reload) {
    if (auto it = entries_.find(entry.id); it != entries_.end() && Servable(it->second, now)) {
      it->second.last_used = ++tick_;
      return CacheGetResult{it->second.forecast, false, {}};
    }
  }
  if (auto it = flights_.find(entry.id); it != flights_.end()) {
    const std::shared_ptr<Flight> flight = it->second;
    const bool keeps_old = !reload && entries_.contains(entry.id);
    ++waiting_;
    flight_done_.wait(lock, [&] { return flight->done; });
    --waiting_;
    return Answer(*flight, keeps_old);
  }
  auto flight = std::make_shared<Flight>();
  flight->keeps_old = !reload && entries_.contains(entry.id);
  flights_.emplace(entry.id, flight);
  lock.unlock();
  return Fly(entry, flight);
}

void ForecastCache::GetAsync(const CatalogEntry& entry, bool reload, CacheGetCallback done) {
  const std::optional<core::FileIdentity> now =
      reload ? std::nullopt : core::IdentifyFile(WatchPath(entry).string());
  std::unique_lock lock(mutex_);
  if (!reload) {
    if (auto it = entries_.find(entry.id); it != entries_.end() && Servable(it->second, now)) {
      it->second.last_used = ++tick_;
      CacheGetResult loaded{it->second.forecast, false, {}};
      lock.unlock();
      done(std::move(loaded));
      return;
    }
  }
  if (auto it = flights_.find(entry.id); it != flights_.end()) {
    ++waiting_;
    ++it->second->joined;
    it->second->callbacks.emplace_back(std::move(done), !reload && entries_.contains(entry.id));
    return;
  }
  auto flight = std::make_shared<Flight>();
  flight->keeps_old = !reload && entries_.contains(entry.id);
  flight->callbacks.emplace_back(std::move(done), flight->keeps_old);
  flights_.emplace(entry.id, flight);
  lock.unlock();
  // The asker is not a waiter: its callback is the flight's first.
  loaders_.Submit([this, entry, flight] { static_cast<void>(Fly(entry, flight)); });
}

core::Result<CacheGetResult> ForecastCache::Fly(const CatalogEntry& entry,
                                                const std::shared_ptr<Flight>& flight) {
  core::Result<core::ForecastGrid> grid = core::Internal("not loaded");
  double load_s = 0.0;
  // Before the read: a file replaced during it then differs at the next use (read again) rather
  // than a new version passing for the old.
  const std::optional<core::FileIdentity> before = core::IdentifyFile(WatchPath(entry).string());
  {
    // No cache-wide lock: loads of different forecasts run side by side (core's NcFile takes
    // turns for the netCDF-C calls themselves); only Get()s of this id wait, on its flight.
    const auto start = std::chrono::steady_clock::now();
    grid = CallLoader(entry);
    load_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  std::unique_lock lock(mutex_);
  ++loads_;
  const bool read_ok = grid.ok();
  core::Result<CacheGetResult> result = core::Internal("not loaded");
  if (grid.ok()) {
    auto loaded = std::make_shared<CachedForecast>();
    loaded->id = entry.id;
    loaded->file_name = entry.file_name;
    loaded->path = WatchPath(entry);
    loaded->grid = std::move(grid).value();
    loaded->bytes = core::BytesHeld(loaded->grid);
    loaded->load_s = load_s;
    std::visit(
        [&](const auto& data) {
          loaded->reference = data->reference;
          loaded->file = data->file ? data->file : before;
        },
        loaded->grid);
    result = Admit(std::move(loaded));
  } else {
    result = grid.status();
  }
  if (!result.ok()) {
    // This version of the file does not load: the copy loaded before answers uses (not asked
    // reloads) until the file changes again.
    if (auto it = entries_.find(entry.id); it != entries_.end()) {
      it->second.refused = before;
      flight->fallback = it->second.forecast;
    }
  }
  flight->result = result;
  flight->done = true;
  flights_.erase(entry.id);
  std::vector<std::pair<CacheGetCallback, bool>> callbacks = std::move(flight->callbacks);
  waiting_ -= flight->joined;
  lock.unlock();
  flight_done_.notify_all();
  if (observer_ != nullptr) {
    observer_->OnForecastRead(load_s, read_ok, result.ok() ? result->evicted.size() : 0);
  }
  for (auto& [callback, keeps_old] : callbacks) callback(Answer(*flight, keeps_old));
  return Answer(*flight, flight->keeps_old);
}

core::Result<CacheGetResult> ForecastCache::Answer(const Flight& flight, bool keeps_old) {
  if (!flight.result->ok() && keeps_old && flight.fallback != nullptr) {
    return CacheGetResult{flight.fallback, false, {}};
  }
  return *flight.result;
}

void ForecastCache::ReleaseRetired() const {
  std::erase_if(retired_, [this](const Retired& copy) {
    if (!copy.forecast.expired()) return false;
    bytes_used_ -= copy.bytes;
    return true;
  });
}

core::Result<CacheGetResult> ForecastCache::Admit(std::shared_ptr<const CachedForecast> loaded) {
  ReleaseRetired();
  // An old copy of the same id (reload) gives way to the new one whatever holds it; a held one
  // stays in bytes_used_ (retired) until released, so it is not evictable room.
  const auto old = entries_.find(loaded->id);
  const bool old_held = old != entries_.end() && old->second.forecast.use_count() > 1;
  const std::size_t old_bytes =
      old != entries_.end() && !old_held ? old->second.forecast->bytes : 0;
  const std::size_t others = bytes_used_ - old_bytes;

  std::size_t evictable = 0;
  std::size_t in_use = 0;
  std::vector<std::string> in_use_ids;
  if (old_held) {
    in_use += old->second.forecast->bytes;
    in_use_ids.push_back(old->first + " (its previous copy)");
  }
  for (const Retired& copy : retired_) in_use += copy.bytes;
  for (const auto& [id, cached] : entries_) {
    if (old != entries_.end() && id == old->first) continue;
    if (cached.forecast.use_count() == 1) {
      evictable += cached.forecast->bytes;
    } else {
      in_use += cached.forecast->bytes;
      in_use_ids.push_back(id);
    }
  }
  if (loaded->bytes > byte_limit_ || others - evictable + loaded->bytes > byte_limit_) {
    std::string message = "forecast '" + loaded->id + "' needs " + DescribeBytes(loaded->bytes) +
                          " but the cache limit is " + DescribeBytes(byte_limit_) + ", of which " +
                          DescribeBytes(in_use) + " is held by forecasts in use";
    if (!in_use_ids.empty()) {
      message += " (";
      for (std::size_t i = 0; i < in_use_ids.size(); ++i) {
        message += (i == 0 ? "" : ", ") + in_use_ids[i];
      }
      message += ")";
    }
    message += "; retry when they are done or raise --cache-bytes";
    return core::ResourceExhausted(std::move(message));
  }

  CacheGetResult result;
  result.loaded_now = true;
  if (old != entries_.end()) {
    if (old_held) retired_.push_back({old->second.forecast, old->second.forecast->bytes});
    bytes_used_ -= old_bytes;
    entries_.erase(old);
  }
  while (bytes_used_ + loaded->bytes > byte_limit_) {
    auto victim = entries_.end();
    for (auto it = entries_.begin(); it != entries_.end(); ++it) {
      if (it->second.forecast.use_count() != 1) continue;
      if (victim == entries_.end() || it->second.last_used < victim->second.last_used) victim = it;
    }
    if (victim == entries_.end()) break;  // cannot happen: checked above
    bytes_used_ -= victim->second.forecast->bytes;
    result.evicted.push_back(victim->first);
    entries_.erase(victim);
  }
  bytes_used_ += loaded->bytes;
  result.forecast = loaded;
  const std::string id = loaded->id;
  entries_.insert_or_assign(id, Entry{std::move(loaded), ++tick_, std::nullopt});
  return result;
}

std::shared_ptr<const CachedForecast> ForecastCache::Find(std::string_view id) {
  const std::lock_guard lock(mutex_);
  const auto it = entries_.find(id);
  if (it == entries_.end()) return nullptr;
  it->second.last_used = ++tick_;
  return it->second.forecast;
}

std::shared_ptr<const CachedForecast> ForecastCache::FindCurrent(std::string_view id, bool touch) {
  std::filesystem::path path;
  {
    const std::lock_guard lock(mutex_);
    const auto it = entries_.find(id);
    if (it == entries_.end()) return nullptr;
    path = it->second.forecast->path;
  }
  const std::optional<core::FileIdentity> now = core::IdentifyFile(path.string());
  const std::lock_guard lock(mutex_);
  const auto it = entries_.find(id);
  if (it == entries_.end() || !Servable(it->second, now)) return nullptr;
  if (touch) it->second.last_used = ++tick_;
  return it->second.forecast;
}

std::vector<std::shared_ptr<const CachedForecast>> ForecastCache::Loaded() const {
  std::vector<std::pair<std::uint64_t, std::shared_ptr<const CachedForecast>>> by_use;
  {
    const std::lock_guard lock(mutex_);
    by_use.reserve(entries_.size());
    for (const auto& [id, cached] : entries_) {
      by_use.emplace_back(cached.last_used, cached.forecast);
    }
  }
  std::sort(by_use.begin(), by_use.end(),
            [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<std::shared_ptr<const CachedForecast>> loaded;
  loaded.reserve(by_use.size());
  for (auto& [tick, forecast] : by_use) loaded.push_back(std::move(forecast));
  return loaded;
}

std::size_t ForecastCache::bytes_used() const {
  const std::lock_guard lock(mutex_);
  ReleaseRetired();
  return bytes_used_;
}

std::size_t ForecastCache::waiting() const {
  const std::lock_guard lock(mutex_);
  return waiting_;
}

std::uint64_t ForecastCache::loads() const {
  const std::lock_guard lock(mutex_);
  return loads_;
}

}  // namespace zermelo::server
