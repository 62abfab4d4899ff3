// ForecastCache: loaded forecasts, immutable and shared by every request, bounded by bytes.
//
// Locks are per forecast: a load of one file never holds up Get()s of another, loaded or not
// (netCDF-C is not thread-safe, so core's NcFile serialises its calls, but not the decoding
// between them). Concurrent requests for one forecast read its file once (single flight); the
// others wait for that read, in their own thread. Memory is bounded by evicting least-recently-used
// forecasts that no request holds; a forecast in use is never evicted, so a request's grid stays
// valid however long it runs.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/status.h"
#include "core/forecast/load_forecast.h"
#include "server/forecast_catalog.h"

namespace zermelo::server {

struct CachedForecast {
  std::string id;
  std::string file_name;
  core::ForecastGrid grid;  // immutable
  std::size_t bytes = 0;    // core::BytesHeld(grid)
  double load_s = 0.0;      // time spent reading the file
};

// Reads one file of the catalog. Called for different entries from several threads at once
// (never twice at once for one id), so it must be thread-safe; core::LoadForecast is.
using ForecastLoader = std::function<core::Result<core::ForecastGrid>(const CatalogEntry&)>;

struct CacheGetResult {
  std::shared_ptr<const CachedForecast> forecast;
  // True when this call read the file or waited for a read of it already under way (the load
  // time then belongs in the answer); false when it was already loaded.
  bool loaded_now = false;
  std::vector<std::string> evicted;  // ids evicted to make room, least recently used first
};

// Told of each file read (for metrics). Called by the Get() that read it, after the read, with no
// lock of the cache held; it must be thread-safe.
class ForecastCacheObserver {
 public:
  virtual ~ForecastCacheObserver() = default;
  // `seconds` reading the file; `ok` false when the read failed; `evicted` entries made room.
  virtual void OnForecastRead(double seconds, bool ok, std::size_t evicted) = 0;
};

class ForecastCache {
 public:
  // byte_limit > 0 (0 is treated as 1: nothing fits). The default loader calls
  // core::LoadForecast(path). Thread-safe.
  explicit ForecastCache(std::size_t byte_limit, ForecastLoader loader = {});
  ~ForecastCache();
  ForecastCache(const ForecastCache&) = delete;
  ForecastCache& operator=(const ForecastCache&) = delete;
  ForecastCache(ForecastCache&&) = delete;
  ForecastCache& operator=(ForecastCache&&) = delete;

  // The forecast, loading it if absent, and marks it recently used. Concurrent Get()s of one id
  // load it once: the others wait for that load and share its result, error included (a failed
  // load is not kept: the next Get tries again). A Get with `reload` while a load of the id is
  // under way shares that load. After a load, least-recently-used entries no request holds are
  // evicted until the new one fits within byte_limit (nothing is evicted when it could not fit
  // even then); an entry in use is never evicted. If it does not fit, RESOURCE_EXHAUSTED names
  // its bytes, the limit and what is in use, and it is not kept. `reload` reads the file again
  // and replaces the entry: requests holding the old copy keep it (it no longer counts in
  // bytes_used); if the reload fails, the old entry stays. Load errors are the loader's (they
  // name the file); a loader that throws gives INTERNAL.
  core::Result<CacheGetResult> Get(const CatalogEntry& entry, bool reload = false);

  // The loaded forecast without loading anything (nullptr when absent); marks it recently used.
  std::shared_ptr<const CachedForecast> Find(std::string_view id);
  // Every loaded forecast, most recently used first.
  std::vector<std::shared_ptr<const CachedForecast>> Loaded() const;

  std::size_t bytes_used() const;
  std::size_t byte_limit() const { return byte_limit_; }
  std::uint64_t loads() const;  // files read so far, failed reads included
  std::size_t waiting() const;  // Get()s now waiting for a load another Get is making

  // Tells `observer` (null: no one) of every file read from now on. Set it before the cache is
  // shared between threads; it must outlive the cache's use.
  void set_observer(ForecastCacheObserver* observer) { observer_ = observer; }

 private:
  struct Entry {
    std::shared_ptr<const CachedForecast> forecast;
    std::uint64_t last_used = 0;  // tick_ when last asked for
  };
  // One load under way; waiters share its outcome.
  struct Flight {
    bool done = false;
    std::optional<core::Result<CacheGetResult>> result;
  };

  // Keeps `loaded` if it fits (evicting what must go); called with mutex_ held.
  core::Result<CacheGetResult> Admit(std::shared_ptr<const CachedForecast> loaded);
  core::Result<core::ForecastGrid> CallLoader(const CatalogEntry& entry);

  const std::size_t byte_limit_;
  const ForecastLoader loader_;
  ForecastCacheObserver* observer_ = nullptr;

  mutable std::mutex mutex_;  // guards everything below; never held during a read
  std::condition_variable flight_done_;
  std::map<std::string, Entry, std::less<>> entries_;
  std::map<std::string, std::shared_ptr<Flight>, std::less<>> flights_;
  std::size_t bytes_used_ = 0;
  std::uint64_t tick_ = 0;
  std::uint64_t loads_ = 0;
  std::size_t waiting_ = 0;
};

// "4.0 GiB (4294967296 bytes)", for messages.
std::string DescribeBytes(std::size_t bytes);

}  // namespace zermelo::server
