// ForecastCache: loaded forecasts, immutable and shared by every request, bounded by bytes.
//
// Locks are per forecast: a load of one file never holds up Get()s of another, loaded or not
// (netCDF-C is not thread-safe, so core's NcFile serialises its calls, but not the decoding
// between them). Concurrent requests for one forecast read its file once (single flight). GetAsync
// reads on the cache's own loader threads and calls back when the forecast is ready, so a request
// waiting for a load holds no thread of the server's work pool; Get (startup, tests) waits in its
// caller's thread. Memory is bounded by evicting least-recently-used
// forecasts that no request holds; a forecast in use is never evicted, so a request's grid stays
// valid however long it runs.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/common/status.h"
#include "core/common/thread_pool.h"
#include "core/forecast/file_identity.h"
#include "core/forecast/load_forecast.h"
#include "core/forecast/reference_time.h"
#include "server/forecast_catalog.h"

namespace zermelo::server {

struct CachedForecast {
  std::string id;
  std::string file_name;
  std::filesystem::path path;     // where it was read from (the catalog's canonical path)
  core::ForecastGrid grid;        // immutable
  std::size_t bytes = 0;          // core::BytesHeld(grid)
  double load_s = 0.0;            // time spent reading the file
  core::ReferenceTime reference;  // the grid's cycle (reference_time.h)
  // The file's version as read: the grid's own (LoadForecast), else its stat before the read (a
  // loader that gives none; a change during the read then shows as a change at the next use).
  std::optional<core::FileIdentity> file;
};

// Whether the file at forecast.path is still the version it was read from (stat: device, inode,
// size, modification time); true when the version is unknown. One stat(2), no lock.
bool FileUnchanged(const CachedForecast& forecast);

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

// GetAsync's answer, called exactly once.
using CacheGetCallback = std::function<void(core::Result<CacheGetResult>)>;

class ForecastCache {
 public:
  // byte_limit > 0 (0 is treated as 1: nothing fits). The default loader calls
  // core::LoadForecast(path). `loader_threads` >= 1 read files for GetAsync: that many loads of
  // different forecasts run at once, the rest queue (each load holds its file's bytes and its
  // decoded arrays, so a few at a time also bounds the memory loads take). Thread-safe. The
  // destructor finishes the loads already asked for (calling their callbacks) and joins.
  explicit ForecastCache(std::size_t byte_limit, ForecastLoader loader = {},
                         int loader_threads = 2);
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
  // and replaces the entry: requests holding the old copy keep it (see below for its bytes); if
  // the reload fails, the old entry stays. Load errors are the loader's (they
  // name the file); a loader that throws gives INTERNAL. A loaded forecast whose file changed on
  // disk since (FileUnchanged false: a new cycle dropped in) is reloaded as with `reload`, except
  // that when that read fails the copy loaded before is returned (and kept for that version of
  // the file: a truncated or half-written file is not read at every use); a deleted file's copy
  // is served.
  // Requests holding the old copy keep it, and its bytes count in bytes_used (they are in memory)
  // until the last of them lets go.
  core::Result<CacheGetResult> Get(const CatalogEntry& entry, bool reload = false);
  // Get without waiting: `done` gets what Get would return, at once on this thread when the
  // forecast is loaded (and not `reload`), else on a loader thread when the load ends (this
  // one's, or one already under way for the id, Get's included). Never called with the cache's
  // lock held, so `done` may call the cache; it must not block (it delays other loads).
  void GetAsync(const CatalogEntry& entry, bool reload, CacheGetCallback done);

  // The loaded forecast without loading anything (nullptr when absent); marks it recently used.
  std::shared_ptr<const CachedForecast> Find(std::string_view id);
  // Find, but nullptr too when its file changed on disk since it was read (the next Get reloads
  // it), unless that version already failed to load (then the copy loaded before is what a use
  // gets). Costs one stat(2), outside the lock. `touch` false leaves the LRU order as it is.
  std::shared_ptr<const CachedForecast> FindCurrent(std::string_view id, bool touch = true);
  // Every loaded forecast, most recently used first.
  std::vector<std::shared_ptr<const CachedForecast>> Loaded() const;

  // Bytes of the loaded forecasts, and of replaced copies still held by requests.
  std::size_t bytes_used() const;
  std::size_t byte_limit() const { return byte_limit_; }
  std::uint64_t loads() const;  // files read so far, failed reads included
  // Get()s and GetAsync()s now waiting for a load another Get or GetAsync is making.
  std::size_t waiting() const;

  // Tells `observer` (null: no one) of every file read from now on. Set it before the cache is
  // shared between threads; it must outlive the cache's use.
  void set_observer(ForecastCacheObserver* observer) { observer_ = observer; }

 private:
  struct Entry {
    std::shared_ptr<const CachedForecast> forecast;
    std::uint64_t last_used = 0;  // tick_ when last asked for
    // A version of the file that failed to load in place of this one (truncated, half written):
    // this copy is served while the file stays that version, and no use reads it again.
    std::optional<core::FileIdentity> refused;
  };
  // One load under way; waiters share its outcome.
  struct Flight {
    bool done = false;
    std::optional<core::Result<CacheGetResult>> result;
    // GetAsync()s waiting for it, each with whether it was a use of a loaded copy (keeps_old).
    std::vector<std::pair<CacheGetCallback, bool>> callbacks;
    std::size_t joined = 0;  // of those, the ones that found it under way
    // Started by a use of a loaded copy whose file changed (no reload asked): if the read
    // fails, the copy loaded before (`fallback`) is its answer, as for a deleted file. A reload
    // asked for gets the error.
    bool keeps_old = false;
    std::shared_ptr<const CachedForecast> fallback;
  };

  // What a waiter of `flight` gets: its result, or the fallback for one that keeps_old.
  static core::Result<CacheGetResult> Answer(const Flight& flight, bool keeps_old);

  // Whether `entry` answers a use while the file is version `now` (nullopt: stat failed, the
  // file is gone: the copy loaded before is served, as before issue 17).
  static bool Servable(const Entry& entry, const std::optional<core::FileIdentity>& now);

  // A copy replaced by a reload while requests held it: in memory until the last lets go.
  struct Retired {
    std::weak_ptr<const CachedForecast> forecast;
    std::size_t bytes = 0;
  };

  // Drops the retired copies no one holds any more from bytes_used_; with mutex_ held.
  void ReleaseRetired() const;
  // Keeps `loaded` if it fits (evicting what must go); called with mutex_ held.
  core::Result<CacheGetResult> Admit(std::shared_ptr<const CachedForecast> loaded);
  core::Result<core::ForecastGrid> CallLoader(const CatalogEntry& entry);
  // Reads the file for `flight` (registered in flights_), admits it, and hands the result to its
  // waiters; called without mutex_.
  core::Result<CacheGetResult> Fly(const CatalogEntry& entry,
                                   const std::shared_ptr<Flight>& flight);

  const std::size_t byte_limit_;
  const ForecastLoader loader_;
  ForecastCacheObserver* observer_ = nullptr;

  mutable std::mutex mutex_;  // guards everything below; never held during a read
  std::condition_variable flight_done_;
  std::map<std::string, Entry, std::less<>> entries_;
  std::map<std::string, std::shared_ptr<Flight>, std::less<>> flights_;
  mutable std::vector<Retired> retired_;
  mutable std::size_t bytes_used_ = 0;  // entries_ and retired_
  std::uint64_t tick_ = 0;
  std::uint64_t loads_ = 0;
  std::size_t waiting_ = 0;
  core::ThreadPool loaders_;  // last: drained and joined before the state above goes
};

// "4.0 GiB (4294967296 bytes)", for messages.
std::string DescribeBytes(std::size_t bytes);

}  // namespace zermelo::server
