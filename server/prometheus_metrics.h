// PrometheusMetrics: the Metrics that /metrics serves (prometheus-cpp). Every name starts with
// "zermelo_"; README.md ("Metrics") lists them and deploy/README.md the ones worth alerting on.
// Counters and histograms are updated as events come (atomics, or one short mutex per
// histogram); the gauges of the work queue and the forecast cache are read from a sampler when
// scraped, so the busy paths never touch them. Thread-safe.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <prometheus/collectable.h>
#include <prometheus/counter.h>
#include <prometheus/family.h>
#include <prometheus/gauge.h>
#include <prometheus/histogram.h>
#include <prometheus/metric_family.h>
#include <prometheus/registry.h>

#include "server/forecast_cache.h"
#include "server/metrics.h"
#include "server/work_queue.h"

namespace zermelo::server {

// The server's state at a scrape.
struct GaugeSample {
  int workers = 0;
  int queue_capacity = 0;
  int jobs_running = 0;
  int jobs_queued = 0;
  std::size_t cache_bytes = 0;
  std::size_t cache_limit_bytes = 0;
  std::size_t cache_entries = 0;
};
// Called at each scrape, from the metrics listener's threads: must be thread-safe.
using GaugeSampler = std::function<GaugeSample()>;
// Reads `queue` and `cache`, which must outlive the sampler's calls.
GaugeSampler ServerGauges(const WorkQueue& queue, const ForecastCache& cache);

class PrometheusMetrics final : public Metrics, public prometheus::Collectable {
 public:
  // The methods of zermelo.v1.Planner, whose series exist (at 0) from the start.
  static constexpr std::array<std::string_view, 7> kMethods = {
      "ListForecasts", "GetForecast",       "LoadForecast",    "SampleCurrents",
      "PlanMission",   "OptimizeDeparture", "CompareForecasts"};

  PrometheusMetrics();
  ~PrometheusMetrics() override;
  PrometheusMetrics(const PrometheusMetrics&) = delete;
  PrometheusMetrics& operator=(const PrometheusMetrics&) = delete;
  PrometheusMetrics(PrometheusMetrics&&) = delete;
  PrometheusMetrics& operator=(PrometheusMetrics&&) = delete;

  // Where the gauges come from; without one they stay 0. Set it before the first scrape.
  void SetGaugeSampler(GaugeSampler sampler) { sampler_ = std::move(sampler); }

  void CallDone(std::string_view method, grpc::StatusCode code, double seconds) override;
  void Refused(Refusal reason) override;
  void CacheLookup(bool hit) override;
  void PlanDone(const core::MissionResult& result) override;
  void OnForecastRead(double seconds, bool ok, std::size_t evicted) override;

  // Samples the gauges, then every metric (what the listener serializes).
  std::vector<prometheus::MetricFamily> Collect() const override;
  // Collect() in Prometheus' text exposition format.
  std::string Scrape() const;

 private:
  static constexpr std::size_t kCodes = 17;  // grpc::StatusCode 0 (OK) to 16 (UNAUTHENTICATED)

  prometheus::Counter& CallCounter(std::size_t method, grpc::StatusCode code);

  std::shared_ptr<prometheus::Registry> registry_;
  GaugeSampler sampler_;

  prometheus::Family<prometheus::Counter>& calls_;
  std::array<std::array<std::atomic<prometheus::Counter*>, kCodes>, kMethods.size()>
      call_counters_{};
  std::array<prometheus::Histogram*, kMethods.size()> latency_{};
  prometheus::Family<prometheus::Histogram>& latency_family_;
  prometheus::Counter& refused_queue_full_;
  prometheus::Counter& refused_shutting_down_;

  prometheus::Gauge& workers_;
  prometheus::Gauge& queue_capacity_;
  prometheus::Gauge& jobs_running_;
  prometheus::Gauge& jobs_queued_;

  prometheus::Gauge& cache_bytes_;
  prometheus::Gauge& cache_limit_bytes_;
  prometheus::Gauge& cache_entries_;
  prometheus::Counter& cache_hits_;
  prometheus::Counter& cache_misses_;
  prometheus::Counter& cache_evictions_;
  prometheus::Histogram& load_seconds_;
  prometheus::Counter& load_failures_;

  prometheus::Counter& plans_reached_;
  prometheus::Counter& plans_approximate_;
  prometheus::Counter& plans_unreachable_;
  prometheus::Histogram& cost_function_calls_;
  prometheus::Histogram& current_model_calls_;
  prometheus::Histogram& settled_nodes_;
  prometheus::Counter& departure_searches_;
  prometheus::Counter& departure_evaluations_;
};

}  // namespace zermelo::server
