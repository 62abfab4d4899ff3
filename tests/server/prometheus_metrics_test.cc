// PrometheusMetrics as Prometheus reads it: events recorded, then the text exposition scraped
// and its lines checked by name, labels and value. Also the forecast cache's read hook, seen
// through a plain recording observer.
#include "server/prometheus_metrics.h"

#include <cstdlib>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/forecast/forecast_data.h"
#include "core/mission/mission.h"
#include "server/forecast_cache.h"

namespace zermelo::server {
namespace {

// The value of the exposition line `series` (name and labels exactly as written), if present.
std::optional<double> Value(const std::string& text, const std::string& series) {
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.starts_with(series + " ")) {
      return std::strtod(line.c_str() + series.size() + 1, nullptr);
    }
  }
  return std::nullopt;
}

TEST(PrometheusMetricsTest, EverySeriesExistsAtZeroBeforeAnyEvent) {
  const PrometheusMetrics metrics;
  const std::string text = metrics.Scrape();
  for (const char* method :
       {"ListForecasts", "LoadForecast", "SampleCurrents", "PlanMission", "OptimizeDeparture"}) {
    const std::string m(method);
    EXPECT_EQ(Value(text, "zermelo_calls_total{code=\"OK\",method=\"" + m + "\"}"), 0.0) << text;
    EXPECT_EQ(Value(text, "zermelo_call_duration_seconds_count{method=\"" + m + "\"}"), 0.0);
  }
  for (const char* series :
       {"zermelo_refusals_total{reason=\"queue_full\"}",
        "zermelo_refusals_total{reason=\"shutting_down\"}",
        "zermelo_plans_total{outcome=\"REACHED\"}", "zermelo_plans_total{outcome=\"UNREACHABLE\"}",
        "zermelo_plans_total{outcome=\"APPROXIMATE\"}", "zermelo_forecast_cache_hits_total",
        "zermelo_forecast_cache_misses_total", "zermelo_forecast_cache_evictions_total",
        "zermelo_forecast_load_seconds_count", "zermelo_jobs_running", "zermelo_jobs_queued",
        "zermelo_forecast_cache_bytes", "zermelo_forecast_cache_entries",
        "zermelo_departure_searches_total", "zermelo_plan_cost_function_calls_count",
        "zermelo_plan_current_model_calls_count", "zermelo_plan_settled_nodes_count"}) {
    EXPECT_EQ(Value(text, series), 0.0) << series << " in\n" << text;
  }
  EXPECT_NE(text.find("# TYPE zermelo_calls_total counter"), std::string::npos);
  EXPECT_NE(text.find("# TYPE zermelo_call_duration_seconds histogram"), std::string::npos);
  EXPECT_NE(text.find("# TYPE zermelo_jobs_running gauge"), std::string::npos);
}

TEST(PrometheusMetricsTest, CallsCountByMethodAndCodeNameWithTheirLatency) {
  PrometheusMetrics metrics;
  metrics.CallDone("PlanMission", grpc::StatusCode::OK, 0.2);
  metrics.CallDone("PlanMission", grpc::StatusCode::OK, 0.003);
  metrics.CallDone("PlanMission", grpc::StatusCode::DEADLINE_EXCEEDED, 700);
  metrics.CallDone("ListForecasts", grpc::StatusCode::UNAUTHENTICATED, 0.0005);
  const std::string text = metrics.Scrape();
  EXPECT_EQ(Value(text, "zermelo_calls_total{code=\"OK\",method=\"PlanMission\"}"), 2.0) << text;
  EXPECT_EQ(Value(text, "zermelo_calls_total{code=\"DEADLINE_EXCEEDED\",method=\"PlanMission\"}"),
            1.0);
  EXPECT_EQ(Value(text, "zermelo_calls_total{code=\"UNAUTHENTICATED\",method=\"ListForecasts\"}"),
            1.0);
  EXPECT_EQ(Value(text, "zermelo_calls_total{code=\"OK\",method=\"ListForecasts\"}"), 0.0);
  // Buckets are cumulative: 0.003 <= 0.005; 0.2 <= 0.25; 700 only from 1000 up.
  const std::string bucket = "zermelo_call_duration_seconds_bucket{method=\"PlanMission\",le=";
  EXPECT_EQ(Value(text, bucket + "\"0.001\"}"), 0.0) << text;
  EXPECT_EQ(Value(text, bucket + "\"0.005\"}"), 1.0);
  EXPECT_EQ(Value(text, bucket + "\"0.25\"}"), 2.0);
  EXPECT_EQ(Value(text, bucket + "\"500\"}"), 2.0);
  EXPECT_EQ(Value(text, bucket + "\"1000\"}"), 3.0);
  EXPECT_EQ(Value(text, bucket + "\"1800\"}"), 3.0);
  EXPECT_EQ(Value(text, bucket + "\"+Inf\"}"), 3.0);
  EXPECT_EQ(Value(text, "zermelo_call_duration_seconds_count{method=\"PlanMission\"}"), 3.0);
  EXPECT_NEAR(*Value(text, "zermelo_call_duration_seconds_sum{method=\"PlanMission\"}"), 700.203,
              1e-6);
  EXPECT_EQ(Value(text, "zermelo_call_duration_seconds_count{method=\"ListForecasts\"}"), 1.0);
}

TEST(PrometheusMetricsTest, RefusalsCountByReason) {
  PrometheusMetrics metrics;
  metrics.Refused(Refusal::kQueueFull);
  metrics.Refused(Refusal::kQueueFull);
  metrics.Refused(Refusal::kShuttingDown);
  const std::string text = metrics.Scrape();
  EXPECT_EQ(Value(text, "zermelo_refusals_total{reason=\"queue_full\"}"), 2.0) << text;
  EXPECT_EQ(Value(text, "zermelo_refusals_total{reason=\"shutting_down\"}"), 1.0);
}

TEST(PrometheusMetricsTest, CacheLookupsAndFileReads) {
  PrometheusMetrics metrics;
  metrics.CacheLookup(false);
  metrics.CacheLookup(true);
  metrics.CacheLookup(true);
  metrics.OnForecastRead(0.5, true, 0);
  metrics.OnForecastRead(30, true, 2);
  metrics.OnForecastRead(0.02, false, 0);
  const std::string text = metrics.Scrape();
  EXPECT_EQ(Value(text, "zermelo_forecast_cache_hits_total"), 2.0) << text;
  EXPECT_EQ(Value(text, "zermelo_forecast_cache_misses_total"), 1.0);
  EXPECT_EQ(Value(text, "zermelo_forecast_cache_evictions_total"), 2.0);
  EXPECT_EQ(Value(text, "zermelo_forecast_load_failures_total"), 1.0);
  EXPECT_EQ(Value(text, "zermelo_forecast_load_seconds_count"), 3.0);
  EXPECT_NEAR(*Value(text, "zermelo_forecast_load_seconds_sum"), 30.52, 1e-9);
  EXPECT_EQ(Value(text, "zermelo_forecast_load_seconds_bucket{le=\"0.5\"}"), 2.0);
  EXPECT_EQ(Value(text, "zermelo_forecast_load_seconds_bucket{le=\"25\"}"), 2.0);
  EXPECT_EQ(Value(text, "zermelo_forecast_load_seconds_bucket{le=\"50\"}"), 3.0);
}

core::MissionResult Result(core::MissionOutcome outcome, std::uint64_t cfc, std::uint64_t cmc,
                           std::uint64_t settled) {
  core::MissionResult result;
  result.outcome = outcome;
  result.plan.stats.cost_function_calls = cfc;
  result.plan.stats.current_model_calls = cmc;
  result.plan.stats.settled_vertices = settled;
  return result;
}

TEST(PrometheusMetricsTest, PlansCountByOutcomeWithTheirSearchFigures) {
  PrometheusMetrics metrics;
  metrics.PlanDone(Result(core::MissionOutcome::kReached, 40000, 2000000, 3000));
  metrics.PlanDone(Result(core::MissionOutcome::kUnreachable, 600, 9000, 20));
  // An approximate plan's searches finished (a later stage was cut short): their figures count.
  metrics.PlanDone(Result(core::MissionOutcome::kApproximate, 300, 1000, 10));
  core::MissionResult departure = Result(core::MissionOutcome::kReached, 100, 200, 300);
  departure.departure.emplace();
  departure.departure->searches = 37;
  metrics.PlanDone(departure);

  const std::string text = metrics.Scrape();
  EXPECT_EQ(Value(text, "zermelo_plans_total{outcome=\"REACHED\"}"), 2.0) << text;
  EXPECT_EQ(Value(text, "zermelo_plans_total{outcome=\"UNREACHABLE\"}"), 1.0);
  EXPECT_EQ(Value(text, "zermelo_plans_total{outcome=\"APPROXIMATE\"}"), 1.0);
  EXPECT_EQ(Value(text, "zermelo_plan_cost_function_calls_count"), 4.0);
  EXPECT_EQ(Value(text, "zermelo_plan_cost_function_calls_sum"), 41000.0);
  EXPECT_EQ(Value(text, "zermelo_plan_cost_function_calls_bucket{le=\"1000\"}"), 3.0);
  EXPECT_EQ(Value(text, "zermelo_plan_cost_function_calls_bucket{le=\"50000\"}"), 4.0);
  EXPECT_EQ(Value(text, "zermelo_plan_current_model_calls_sum"), 2010200.0);
  EXPECT_EQ(Value(text, "zermelo_plan_current_model_calls_bucket{le=\"10000\"}"), 3.0);
  EXPECT_EQ(Value(text, "zermelo_plan_settled_nodes_sum"), 3330.0);
  EXPECT_EQ(Value(text, "zermelo_plan_settled_nodes_bucket{le=\"25\"}"), 2.0);
  EXPECT_EQ(Value(text, "zermelo_departure_searches_total"), 1.0);
  EXPECT_EQ(Value(text, "zermelo_departure_evaluations_total"), 37.0);
}

TEST(PrometheusMetricsTest, GaugesAreReadFromTheSamplerAtEachScrape) {
  PrometheusMetrics metrics;
  GaugeSample sample;
  sample.workers = 4;
  sample.queue_capacity = 16;
  sample.jobs_running = 3;
  sample.jobs_queued = 7;
  sample.cache_bytes = std::size_t{3} << 30;
  sample.cache_limit_bytes = std::size_t{4} << 30;
  sample.cache_entries = 2;
  metrics.SetGaugeSampler([&sample] { return sample; });
  std::string text = metrics.Scrape();
  EXPECT_EQ(Value(text, "zermelo_workers"), 4.0) << text;
  EXPECT_EQ(Value(text, "zermelo_queue_capacity"), 16.0);
  EXPECT_EQ(Value(text, "zermelo_jobs_running"), 3.0);
  EXPECT_EQ(Value(text, "zermelo_jobs_queued"), 7.0);
  EXPECT_EQ(Value(text, "zermelo_forecast_cache_bytes"), 3221225472.0);
  EXPECT_EQ(Value(text, "zermelo_forecast_cache_limit_bytes"), 4294967296.0);
  EXPECT_EQ(Value(text, "zermelo_forecast_cache_entries"), 2.0);
  sample.jobs_running = 0;
  sample.jobs_queued = 0;
  text = metrics.Scrape();
  EXPECT_EQ(Value(text, "zermelo_jobs_running"), 0.0) << text;
  EXPECT_EQ(Value(text, "zermelo_jobs_queued"), 0.0);
}

// Records what the cache reports.
class RecordingObserver final : public ForecastCacheObserver {
 public:
  struct Read {
    bool ok;
    std::size_t evicted;
  };
  void OnForecastRead(double seconds, bool ok, std::size_t evicted) override {
    const std::lock_guard lock(mutex_);
    EXPECT_GE(seconds, 0.0);
    reads_.push_back({ok, evicted});
  }
  std::vector<Read> reads() {
    const std::lock_guard lock(mutex_);
    return reads_;
  }

 private:
  std::mutex mutex_;
  std::vector<Read> reads_;
};

core::ForecastGrid Grid(std::size_t floats) {
  auto data = std::make_shared<core::ForecastData>();
  data->u_mps.assign(floats, 0.5F);
  return std::shared_ptr<const core::ForecastData>(std::move(data));
}

TEST(ForecastCacheObserverTest, EveryFileReadIsReportedOnceWithItsEvictions) {
  constexpr std::size_t kFloats = 1000;
  const std::size_t one = core::BytesHeld(Grid(kFloats));
  ForecastCache cache(one * 2 + one / 2, [](const CatalogEntry& entry) {
    if (entry.id == "broken") return core::Result<core::ForecastGrid>(core::NotFound("gone"));
    return core::Result<core::ForecastGrid>(Grid(kFloats));
  });
  RecordingObserver observer;
  cache.set_observer(&observer);
  const auto entry = [](const std::string& id) {
    return CatalogEntry{id, id + ".nc", "/nowhere/" + id + ".nc"};
  };
  ASSERT_TRUE(cache.Get(entry("a")).ok());
  ASSERT_TRUE(cache.Get(entry("a")).ok());  // a hit: no read
  ASSERT_TRUE(cache.Get(entry("b")).ok());
  ASSERT_FALSE(cache.Get(entry("broken")).ok());
  ASSERT_TRUE(cache.Get(entry("c")).ok());        // two fit: "a" (least recently used) goes
  ASSERT_TRUE(cache.Get(entry("c"), true).ok());  // a reload reads again, replacing itself
  const std::vector<RecordingObserver::Read> reads = observer.reads();
  ASSERT_EQ(reads.size(), 5U);
  EXPECT_TRUE(reads[0].ok && reads[0].evicted == 0);
  EXPECT_TRUE(reads[1].ok && reads[1].evicted == 0);
  EXPECT_TRUE(!reads[2].ok && reads[2].evicted == 0);
  EXPECT_TRUE(reads[3].ok && reads[3].evicted == 1);
  EXPECT_TRUE(reads[4].ok && reads[4].evicted == 0);
  EXPECT_EQ(cache.loads(), 5U);
}

}  // namespace
}  // namespace zermelo::server
