// What PlannerService records, through the in-process server and the text Prometheus scrapes:
// calls by method and status code, plan outcomes with the figures the client was sent, refusals,
// and cache hits, misses and file reads.
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <sstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "server/prometheus_metrics.h"
#include "tests/server/service_fixture.h"
#include "tests/server/temp_dir.h"
#include "tests/support/test_paths.h"

namespace zermelo::server {
namespace {

using test::InProcessServer;
using test::JetP1;
using test::PlanStream;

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

// A call is counted in its OnDone, which may run just after the client has its status: polls
// the scrape until `series` reaches `value` (a minute at most: a guard, not a verdict).
bool WaitForValue(const PrometheusMetrics& metrics, const std::string& series, double value) {
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::minutes(1);
  while (Value(metrics.Scrape(), series) != value) {
    if (std::chrono::steady_clock::now() > give_up) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

ServerConfig NoForecastDir() {
  ServerConfig config;
  config.cache_bytes = std::size_t{1} << 30;
  return config;
}

TEST(ServiceMetricsTest, APlanIsCountedWithItsStatusOutcomeAndSearchFigures) {
  PrometheusMetrics metrics;
  InProcessServer server(NoForecastDir(), 2, 4, &metrics);
  const PlanStream stream = test::Plan(server.stub(), JetP1());
  ASSERT_TRUE(stream.status.ok()) << stream.status.error_message();
  ASSERT_NE(stream.result(), nullptr);
  ASSERT_EQ(stream.result()->outcome(), v1::OUTCOME_REACHED);
  const v1::PlanStats& sent = stream.result()->plan().stats();

  v1::SampleCurrentsRequest sample;
  sample.set_forecast_id("no-such-forecast");
  sample.add_points()->mutable_frame()->set_x(1);
  v1::SampleCurrentsResponse sampled;
  grpc::ClientContext context;
  const grpc::Status missing = server.stub().SampleCurrents(&context, sample, &sampled);
  ASSERT_EQ(missing.error_code(), grpc::StatusCode::NOT_FOUND) << missing.error_message();

  ASSERT_TRUE(
      WaitForValue(metrics, "zermelo_calls_total{code=\"OK\",method=\"PlanMission\"}", 1.0));
  ASSERT_TRUE(WaitForValue(
      metrics, "zermelo_calls_total{code=\"NOT_FOUND\",method=\"SampleCurrents\"}", 1.0));
  const std::string text = metrics.Scrape();
  EXPECT_EQ(Value(text, "zermelo_call_duration_seconds_count{method=\"PlanMission\"}"), 1.0);
  EXPECT_GT(*Value(text, "zermelo_call_duration_seconds_sum{method=\"PlanMission\"}"), 0.0);
  EXPECT_EQ(Value(text, "zermelo_plans_total{outcome=\"REACHED\"}"), 1.0) << text;
  EXPECT_EQ(Value(text, "zermelo_plans_total{outcome=\"UNREACHABLE\"}"), 0.0);
  // The histograms hold the figures the client was sent.
  EXPECT_GT(sent.cost_function_calls(), 0);
  EXPECT_EQ(Value(text, "zermelo_plan_cost_function_calls_sum"),
            static_cast<double>(sent.cost_function_calls()));
  EXPECT_EQ(Value(text, "zermelo_plan_current_model_calls_sum"),
            static_cast<double>(sent.current_model_calls()));
  EXPECT_EQ(Value(text, "zermelo_plan_settled_nodes_sum"),
            static_cast<double>(sent.settled_vertices()));
  EXPECT_EQ(Value(text, "zermelo_departure_searches_total"), 0.0);
  EXPECT_EQ(Value(text, "zermelo_refusals_total{reason=\"queue_full\"}"), 0.0);
}

TEST(ServiceMetricsTest, RefusalsAreCountedByReason) {
  PrometheusMetrics metrics;
  InProcessServer server(NoForecastDir(), 1, 0, &metrics);
  // A plan of millions of vertices holds the one worker until cancelled.
  v1::MissionRequest heavy = JetP1();
  heavy.set_grid_spacing_m(0.02);
  heavy.set_method(v1::SEARCH_METHOD_TVE);
  heavy.set_path(v1::PATH_QUALITY_GRAPH);
  grpc::ClientContext busy_context;
  v1::PlanMissionRequest busy;
  *busy.mutable_mission() = heavy;
  auto busy_reader = server.stub().PlanMission(&busy_context, busy);
  v1::PlanMissionEvent event;
  while (busy_reader->Read(&event)) {
    if (event.has_progress() && event.progress().stage() == v1::STAGE_SEARCHING) break;
  }
  const PlanStream refused = test::Plan(server.stub(), JetP1());
  ASSERT_EQ(refused.status.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  busy_context.TryCancel();
  while (busy_reader->Read(&event)) {
  }
  EXPECT_EQ(busy_reader->Finish().error_code(), grpc::StatusCode::CANCELLED);
  ASSERT_TRUE(server.queue().WaitIdle(std::chrono::steady_clock::now() + std::chrono::minutes(1)));
  server.service().BeginShutdown();
  EXPECT_EQ(test::Plan(server.stub(), JetP1()).status.error_code(), grpc::StatusCode::UNAVAILABLE);

  EXPECT_TRUE(WaitForValue(
      metrics, "zermelo_calls_total{code=\"RESOURCE_EXHAUSTED\",method=\"PlanMission\"}", 1.0));
  EXPECT_TRUE(
      WaitForValue(metrics, "zermelo_calls_total{code=\"CANCELLED\",method=\"PlanMission\"}", 1.0));
  EXPECT_TRUE(WaitForValue(
      metrics, "zermelo_calls_total{code=\"UNAVAILABLE\",method=\"PlanMission\"}", 1.0));
  const std::string text = metrics.Scrape();
  EXPECT_EQ(Value(text, "zermelo_refusals_total{reason=\"queue_full\"}"), 1.0) << text;
  EXPECT_EQ(Value(text, "zermelo_refusals_total{reason=\"shutting_down\"}"), 1.0);
  EXPECT_EQ(Value(text, "zermelo_plans_total{outcome=\"REACHED\"}"), 0.0);
}

TEST(ServiceMetricsTest, CacheHitsMissesReadsAndGauges) {
  const test_util::TempDir dir;
  ASSERT_FALSE(dir.path().empty());
  std::filesystem::copy_file(test_paths::TestNcDir() + "/forecast_packed.nc",
                             dir.path() / "forecast_packed.nc");
  ServerConfig config = NoForecastDir();
  config.forecast_dir = dir.path().string();
  PrometheusMetrics metrics;
  InProcessServer server(config, 2, 4, &metrics);
  metrics.SetGaugeSampler(ServerGauges(server.queue(), server.cache()));

  for (int k = 0; k < 2; ++k) {  // read the first time, then found loaded
    v1::LoadForecastRequest request;
    request.set_id("forecast_packed");
    v1::LoadForecastResponse response;
    grpc::ClientContext context;
    const grpc::Status status = server.stub().LoadForecast(&context, request, &response);
    ASSERT_TRUE(status.ok()) << status.error_message();
  }
  v1::LoadForecastRequest absent;
  absent.set_id("absent");
  v1::LoadForecastResponse response;
  grpc::ClientContext context;
  ASSERT_EQ(server.stub().LoadForecast(&context, absent, &response).error_code(),
            grpc::StatusCode::NOT_FOUND);

  ASSERT_TRUE(
      WaitForValue(metrics, "zermelo_calls_total{code=\"OK\",method=\"LoadForecast\"}", 2.0));
  // A worker finishes its job just after it finishes the call.
  ASSERT_TRUE(server.queue().WaitIdle(std::chrono::steady_clock::now() + std::chrono::minutes(1)));
  const std::string text = metrics.Scrape();
  EXPECT_EQ(Value(text, "zermelo_forecast_cache_misses_total"), 1.0) << text;
  EXPECT_EQ(Value(text, "zermelo_forecast_cache_hits_total"), 1.0);
  EXPECT_EQ(Value(text, "zermelo_forecast_load_seconds_count"), 1.0);
  EXPECT_EQ(Value(text, "zermelo_forecast_load_failures_total"), 0.0);
  EXPECT_EQ(Value(text, "zermelo_forecast_cache_entries"), 1.0);
  EXPECT_GT(server.cache().bytes_used(), 0U);
  EXPECT_EQ(Value(text, "zermelo_forecast_cache_bytes"),
            static_cast<double>(server.cache().bytes_used()));
  EXPECT_EQ(Value(text, "zermelo_forecast_cache_limit_bytes"), 1073741824.0);
  EXPECT_EQ(Value(text, "zermelo_workers"), 2.0);
  EXPECT_EQ(Value(text, "zermelo_queue_capacity"), 4.0);
  EXPECT_EQ(Value(text, "zermelo_jobs_running"), 0.0);
}

}  // namespace
}  // namespace zermelo::server
