#include "server/prometheus_metrics.h"

#include <cctype>
#include <cmath>
#include <string>
#include <utility>

#include <prometheus/text_serializer.h>

#include "core/mission/mission.h"
#include "server/status_mapping.h"

namespace zermelo::server {
namespace {

using prometheus::Counter;
using prometheus::Family;
using prometheus::Gauge;
using prometheus::Histogram;
using prometheus::Registry;

// 1, 2.5 and 5 times each power of ten from 10^first to 10^last, then 10^last.
Histogram::BucketBoundaries Decades(int first, int last) {
  Histogram::BucketBoundaries bounds;
  for (int exponent = first; exponent < last; ++exponent) {
    const double decade = std::pow(10.0, exponent);
    for (const double step : {1.0, 2.5, 5.0}) bounds.push_back(step * decade);
  }
  bounds.push_back(std::pow(10.0, last));
  return bounds;
}

// Calls last from a millisecond (ListForecasts) to the longest deadline worth waiting for.
Histogram::BucketBoundaries LatencyBuckets() {
  Histogram::BucketBoundaries bounds = Decades(-3, 3);
  bounds.push_back(1800);
  return bounds;
}

Family<Counter>& CounterFamily(Registry& registry, const std::string& name,
                               const std::string& help) {
  return prometheus::BuildCounter().Name(name).Help(help).Register(registry);
}

Counter& SingleCounter(Registry& registry, const std::string& name, const std::string& help,
                       const prometheus::Labels& labels = {}) {
  return CounterFamily(registry, name, help).Add(labels);
}

Gauge& SingleGauge(Registry& registry, const std::string& name, const std::string& help) {
  return prometheus::BuildGauge().Name(name).Help(help).Register(registry).Add({});
}

Histogram& SingleHistogram(Registry& registry, const std::string& name, const std::string& help,
                           const Histogram::BucketBoundaries& buckets) {
  return prometheus::BuildHistogram().Name(name).Help(help).Register(registry).Add({}, buckets);
}

constexpr const char* kPlans = "zermelo_plans_total";
constexpr const char* kPlansHelp =
    "Missions planned to an outcome: REACHED, APPROXIMATE (stopped by the deadline or a cancel "
    "after a route existed, that route kept), or UNREACHABLE";

// The outcome's label: core's name (the one spelling), upper-case as the proto's OUTCOME_ names.
prometheus::Labels OutcomeLabel(core::MissionOutcome outcome) {
  std::string name(core::MissionOutcomeName(outcome));
  for (char& c : name) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return {{"outcome", name}};
}
constexpr const char* kRefusals = "zermelo_refusals_total";
constexpr const char* kRefusalsHelp =
    "Calls refused before any work: reason queue_full (RESOURCE_EXHAUSTED) or shutting_down "
    "(UNAVAILABLE)";

}  // namespace

GaugeSampler ServerGauges(const WorkQueue& queue, const ForecastCache& cache) {
  return [&queue, &cache] {
    GaugeSample sample;
    sample.workers = queue.threads();
    sample.queue_capacity = queue.queue_capacity();
    sample.jobs_running = queue.running();
    sample.jobs_queued = queue.queued();
    sample.cache_bytes = cache.bytes_used();
    sample.cache_limit_bytes = cache.byte_limit();
    sample.cache_entries = cache.Loaded().size();
    return sample;
  };
}

PrometheusMetrics::PrometheusMetrics()
    : registry_(std::make_shared<Registry>()),
      calls_(CounterFamily(*registry_, "zermelo_calls_total",
                           "Planner calls finished, by method and the gRPC status code the client "
                           "saw")),
      latency_family_(prometheus::BuildHistogram()
                          .Name("zermelo_call_duration_seconds")
                          .Help("Planner call latency from arrival to the status, by method")
                          .Register(*registry_)),
      refused_queue_full_(
          SingleCounter(*registry_, kRefusals, kRefusalsHelp, {{"reason", "queue_full"}})),
      refused_shutting_down_(
          SingleCounter(*registry_, kRefusals, kRefusalsHelp, {{"reason", "shutting_down"}})),
      workers_(SingleGauge(*registry_, "zermelo_workers", "Planning threads (--pool-threads)")),
      queue_capacity_(SingleGauge(*registry_, "zermelo_queue_capacity",
                                  "Jobs that may wait beyond those running (--queue-size)")),
      jobs_running_(SingleGauge(*registry_, "zermelo_jobs_running", "Jobs running on a worker")),
      jobs_queued_(
          SingleGauge(*registry_, "zermelo_jobs_queued", "Jobs admitted, waiting for a worker")),
      cache_bytes_(SingleGauge(*registry_, "zermelo_forecast_cache_bytes",
                               "Memory of the forecasts loaded in the cache")),
      cache_limit_bytes_(SingleGauge(*registry_, "zermelo_forecast_cache_limit_bytes",
                                     "The cache's bound (--cache-bytes)")),
      cache_entries_(SingleGauge(*registry_, "zermelo_forecast_cache_entries",
                                 "Forecasts loaded in the cache")),
      cache_hits_(SingleCounter(*registry_, "zermelo_forecast_cache_hits_total",
                                "Requests whose forecast file was loaded already")),
      cache_misses_(
          SingleCounter(*registry_, "zermelo_forecast_cache_misses_total",
                        "Requests whose forecast file had to be read (or was being read)")),
      cache_evictions_(SingleCounter(*registry_, "zermelo_forecast_cache_evictions_total",
                                     "Forecasts evicted to make room for another")),
      load_seconds_(SingleHistogram(*registry_, "zermelo_forecast_load_seconds",
                                    "Time to read one forecast file, failed reads included",
                                    Decades(-2, 3))),
      load_failures_(SingleCounter(*registry_, "zermelo_forecast_load_failures_total",
                                   "Forecast file reads that failed")),
      plans_reached_(SingleCounter(*registry_, kPlans, kPlansHelp,
                                   OutcomeLabel(core::MissionOutcome::kReached))),
      plans_approximate_(SingleCounter(*registry_, kPlans, kPlansHelp,
                                       OutcomeLabel(core::MissionOutcome::kApproximate))),
      plans_unreachable_(SingleCounter(*registry_, kPlans, kPlansHelp,
                                       OutcomeLabel(core::MissionOutcome::kUnreachable))),
      cost_function_calls_(SingleHistogram(
          *registry_, "zermelo_plan_cost_function_calls",
          "Cost-function calls (CFC) per plan returned, over its searches", Decades(2, 10))),
      current_model_calls_(SingleHistogram(
          *registry_, "zermelo_plan_current_model_calls",
          "Current-model calls (CMC) per plan returned, over its searches", Decades(2, 11))),
      settled_nodes_(SingleHistogram(*registry_, "zermelo_plan_settled_nodes",
                                     "Graph vertices settled per plan returned, over its searches",
                                     Decades(1, 9))),
      departure_searches_(SingleCounter(*registry_, "zermelo_departure_searches_total",
                                        "Departure-time searches completed (OptimizeDeparture)")),
      departure_evaluations_(
          SingleCounter(*registry_, "zermelo_departure_evaluations_total",
                        "Departures evaluated by the departure searches (samples and Brent's)")) {
  const Histogram::BucketBoundaries buckets = LatencyBuckets();
  for (std::size_t m = 0; m < kMethods.size(); ++m) {
    latency_[m] = &latency_family_.Add({{"method", std::string(kMethods[m])}}, buckets);
    CallCounter(m, grpc::StatusCode::OK);  // the series exists before the first call
  }
}

PrometheusMetrics::~PrometheusMetrics() = default;

Counter& PrometheusMetrics::CallCounter(std::size_t method, grpc::StatusCode code) {
  std::atomic<Counter*>& slot = call_counters_.at(method).at(static_cast<std::size_t>(code));
  Counter* counter = slot.load(std::memory_order_acquire);
  if (counter == nullptr) {
    // Family::Add returns the one counter of these labels, so a race stores the same pointer.
    counter = &calls_.Add(
        {{"method", std::string(kMethods.at(method))}, {"code", std::string(CodeName(code))}});
    slot.store(counter, std::memory_order_release);
  }
  return *counter;
}

void PrometheusMetrics::CallDone(std::string_view method, grpc::StatusCode code, double seconds) {
  const auto known = static_cast<std::size_t>(code) < kCodes;
  for (std::size_t m = 0; m < kMethods.size(); ++m) {
    if (kMethods[m] != method) continue;
    if (known) {
      CallCounter(m, code).Increment();
    } else {
      calls_.Add({{"method", std::string(method)}, {"code", std::string(CodeName(code))}})
          .Increment();
    }
    latency_[m]->Observe(seconds);
    return;
  }
  // Not a Planner method (none is served today): counted, without a latency series.
  calls_.Add({{"method", std::string(method)}, {"code", std::string(CodeName(code))}}).Increment();
}

void PrometheusMetrics::Refused(Refusal reason) {
  switch (reason) {
    case Refusal::kQueueFull:
      refused_queue_full_.Increment();
      return;
    case Refusal::kShuttingDown:
      refused_shutting_down_.Increment();
      return;
  }
}

void PrometheusMetrics::CacheLookup(bool hit) {
  (hit ? cache_hits_ : cache_misses_).Increment();
}

void PrometheusMetrics::OnForecastRead(double seconds, bool ok, std::size_t evicted) {
  load_seconds_.Observe(seconds);
  if (!ok) load_failures_.Increment();
  if (evicted > 0) cache_evictions_.Increment(static_cast<double>(evicted));
}

void PrometheusMetrics::PlanDone(const core::MissionResult& result) {
  switch (result.outcome) {
    case core::MissionOutcome::kReached:
      plans_reached_.Increment();
      break;
    case core::MissionOutcome::kApproximate:
      plans_approximate_.Increment();  // its searches finished: a later stage was cut short
      break;
    case core::MissionOutcome::kUnreachable:
      plans_unreachable_.Increment();
      break;
  }
  const core::PlanStats& stats = result.plan.stats;
  cost_function_calls_.Observe(static_cast<double>(stats.cost_function_calls));
  current_model_calls_.Observe(static_cast<double>(stats.current_model_calls));
  settled_nodes_.Observe(static_cast<double>(stats.settled_vertices));
  if (result.departure) {
    departure_searches_.Increment();
    departure_evaluations_.Increment(static_cast<double>(result.departure->searches));
  }
}

std::vector<prometheus::MetricFamily> PrometheusMetrics::Collect() const {
  if (sampler_) {
    const GaugeSample sample = sampler_();
    workers_.Set(sample.workers);
    queue_capacity_.Set(sample.queue_capacity);
    jobs_running_.Set(sample.jobs_running);
    jobs_queued_.Set(sample.jobs_queued);
    cache_bytes_.Set(static_cast<double>(sample.cache_bytes));
    cache_limit_bytes_.Set(static_cast<double>(sample.cache_limit_bytes));
    cache_entries_.Set(static_cast<double>(sample.cache_entries));
  }
  return registry_->Collect();
}

std::string PrometheusMetrics::Scrape() const {
  return prometheus::TextSerializer().Serialize(Collect());
}

}  // namespace zermelo::server
