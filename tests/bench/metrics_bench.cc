// zermelo-metrics-bench: what recording costs, per event, with PrometheusMetrics and with the
// no-op NoMetrics, and what one scrape costs; a plan records a call, a plan outcome and a cache
// lookup or two, so these bound the metrics' CPU per plan. Figures, not a test (run by hand,
// release build): `zermelo-metrics-bench [--events N] [--threads T]`.
#include <chrono>
#include <cstdio>
#include <exception>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/mission/mission.h"
#include "server/metrics.h"
#include "server/prometheus_metrics.h"
#include "tests/bench/bench_main.h"

namespace {

using zermelo::bench::Clock;

// ns per call of `record`, called `events` times on each of `threads` threads at once.
double NsPerEvent(int events, int threads, const std::function<void(int)>& record) {
  const auto started = Clock::now();
  std::vector<std::thread> workers;
  workers.reserve(static_cast<std::size_t>(threads));
  for (int t = 0; t < threads; ++t) {
    workers.emplace_back([&] {
      for (int k = 0; k < events; ++k) record(k);
    });
  }
  for (std::thread& worker : workers) worker.join();
  const double ns = std::chrono::duration<double, std::nano>(Clock::now() - started).count();
  return ns / events;  // wall per event on each thread: contention shows as a larger figure
}

}  // namespace

namespace zermelo::bench {

int BenchMain(int argc, char** argv) {
  CLI::App app{"zermelo-metrics-bench: ns per recorded event, Prometheus metrics against none"};
  int events = 1000000;
  int threads = 1;
  app.add_option("--events", events, "events per thread")->capture_default_str();
  app.add_option("--threads", threads, "threads recording at once")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  zermelo::server::PrometheusMetrics prometheus;
  zermelo::server::Metrics& none = zermelo::server::NoMetrics();
  zermelo::core::MissionResult plan;
  plan.outcome = zermelo::core::MissionOutcome::kReached;
  plan.plan.stats.cost_function_calls = 123456;
  plan.plan.stats.current_model_calls = 4567890;
  plan.plan.stats.settled_vertices = 23456;

  struct Case {
    const char* name;
    std::function<void(zermelo::server::Metrics&, int)> record;
  };
  const std::vector<Case> cases = {
      {"CallDone(PlanMission, OK)",
       [](zermelo::server::Metrics& m, int k) {
         m.CallDone("PlanMission", grpc::StatusCode::OK, 0.001 * (k % 1000));
       }},
      {"CallDone(ListForecasts, NOT_FOUND)",
       [](zermelo::server::Metrics& m, int k) {
         m.CallDone("ListForecasts", grpc::StatusCode::NOT_FOUND, 0.0001 * (k % 100));
       }},
      {"PlanDone(REACHED)", [&plan](zermelo::server::Metrics& m, int) { m.PlanDone(plan); }},
      {"CacheLookup(hit)", [](zermelo::server::Metrics& m, int) { m.CacheLookup(true); }},
      {"Refused(queue_full)",
       [](zermelo::server::Metrics& m, int) { m.Refused(zermelo::server::Refusal::kQueueFull); }},
  };
  std::printf("%d events per thread, %d thread(s); ns per event (wall, per thread)\n", events,
              threads);
  std::printf("%-36s %12s %12s\n", "event", "prometheus", "none");
  for (const Case& c : cases) {
    const double on = NsPerEvent(events, threads, [&](int k) { c.record(prometheus, k); });
    const double off = NsPerEvent(events, threads, [&](int k) { c.record(none, k); });
    std::printf("%-36s %12.1f %12.1f\n", c.name, on, off);
  }
  constexpr int kScrapes = 200;
  const auto started = Clock::now();
  std::size_t bytes = 0;
  for (int k = 0; k < kScrapes; ++k) bytes += prometheus.Scrape().size();
  const double us =
      std::chrono::duration<double, std::micro>(Clock::now() - started).count() / kScrapes;
  std::printf("Scrape(): %.1f us each, %zu bytes of text\n", us, bytes / kScrapes);
  return 0;
}
}  // namespace zermelo::bench
