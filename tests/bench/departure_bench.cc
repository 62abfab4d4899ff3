// zermelo-departure-bench: the optimal departure time on the meandering jet, case P1 (DESIGN.md),
// against a brute-force scan of the same planner (ZA*TVE, grid 0.4, 3 sectors, speed 0.5).
//
// Not a test: it prints figures (or one JSON object with --json) for a person to read. "N
// threads" means the calling thread plus a ThreadPool of N - 1 workers: the departure search
// always works on its calling thread too. The optimizer is timed --repeat times at 1 and at N
// threads, alternating, and every wall time is printed, since the machine may be shared.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "core/common/thread_pool.h"
#include "core/departure/departure_search.h"
#include "core/field/analytic_fields.h"
#include "core/graph/grid_graph.h"
#include "core/search/search.h"
#include "tests/bench/bench_main.h"
#include "tests/bench/text_table.h"
#include "tests/support/jet_cases.h"

namespace zermelo::bench {
namespace {

constexpr int kSectors = test_support::kJetSectors;
constexpr double kSpeed = test_support::kJetSpeed;
const core::Vec2 kStart = test_support::kJetP1.start;
const core::Vec2 kGoal = test_support::kJetP1.goal;

core::DepartureEvaluator JetEvaluator(const core::MeanderingJet& jet,
                                      const core::GridGraph& graph) {
  return [&jet, &graph](
             double t, const core::StopCondition& stop) -> core::Result<core::DepartureEvaluation> {
    core::SearchProblem problem;
    problem.graph = &graph;
    problem.field = &jet;
    problem.start = kStart;
    problem.goal = kGoal;
    problem.depart_time = t;
    problem.cost.speed = kSpeed;
    const core::Result<core::SearchResult> result = core::Search(problem, {}, stop);
    if (!result.ok()) return result.status();
    if (result->outcome == core::SearchOutcome::kReached) {
      return core::DepartureEvaluation::Reached(result->travel_time);
    }
    if (result->outcome == core::SearchOutcome::kUnreachable) {
      return core::DepartureEvaluation::Excluded("goal unreachable");
    }
    return core::Status(core::StatusCode::kCancelled, "search stopped");
  };
}

// A pool for `threads` threads in all (the caller is one of them), or none for one thread.
std::unique_ptr<core::ThreadPool> PoolFor(int threads) {
  return threads > 1 ? std::make_unique<core::ThreadPool>(threads - 1) : nullptr;
}

struct Scan {
  double best_depart_time = std::numeric_limits<double>::quiet_NaN();
  double best_travel_time = std::numeric_limits<double>::infinity();
  int searches = 0;
  double wall_s = 0.0;
};

// Every departure at `step` over the window, spread over `threads` threads like the optimizer's
// sampling.
Scan BruteForce(const core::DepartureEvaluator& evaluate, double begin, double end, double step,
                int threads) {
  const int count = static_cast<int>(std::floor((end - begin) / step + 1e-9)) + 1;
  std::vector<std::optional<double>> times(static_cast<std::size_t>(count));
  const std::unique_ptr<core::ThreadPool> pool = PoolFor(threads);
  const Clock::time_point started = Clock::now();
  core::ParallelFor(count, pool.get(), [&](int i) {
    const core::Result<core::DepartureEvaluation> e = evaluate(begin + i * step, {});
    if (!e.ok()) throw std::runtime_error(e.status().ToString());
    times[static_cast<std::size_t>(i)] = e->travel_time;
    return true;
  });
  Scan scan;
  scan.wall_s = SecondsSince(started);
  scan.searches = count;
  for (int i = 0; i < count; ++i) {
    const std::optional<double>& t = times[static_cast<std::size_t>(i)];
    if (t && *t < scan.best_travel_time) {
      scan.best_travel_time = *t;
      scan.best_depart_time = begin + i * step;
    }
  }
  return scan;
}

struct Timed {
  core::DepartureResult result;
  double wall_s = 0.0;
  double cpu_s = 0.0;  // process CPU time over the run
  // Sum of the threads' time inside the evaluator over the busiest thread's: the speed-up this
  // schedule would give on otherwise idle cores, whatever the machine's load.
  double balance = 0.0;
};

// Runs the optimizer on `threads` threads, timing each thread's evaluations.
Timed Optimize(const core::DepartureEvaluator& evaluate, const core::DepartureOptions& options,
               int threads) {
  std::mutex mutex;
  std::map<std::thread::id, double> busy_s;
  const core::DepartureEvaluator timed = [&](double t, const core::StopCondition& stop) {
    const Clock::time_point started = Clock::now();
    core::Result<core::DepartureEvaluation> e = evaluate(t, stop);
    const double seconds = SecondsSince(started);
    const std::lock_guard lock(mutex);
    busy_s[std::this_thread::get_id()] += seconds;
    return e;
  };
  const std::unique_ptr<core::ThreadPool> pool = PoolFor(threads);
  const std::clock_t cpu_started = std::clock();
  const Clock::time_point started = Clock::now();
  core::Result<core::DepartureResult> result =
      core::OptimizeDeparture(timed, timed, options, pool.get());
  const double wall_s = SecondsSince(started);
  const double cpu_s = static_cast<double>(std::clock() - cpu_started) / CLOCKS_PER_SEC;
  if (!result.ok()) throw std::runtime_error(result.status().ToString());
  double total_s = 0.0;
  double max_s = 0.0;
  for (const auto& [id, seconds] : busy_s) {
    total_s += seconds;
    max_s = std::max(max_s, seconds);
  }
  return {std::move(result).value(), wall_s, cpu_s, total_s / max_s};
}

}  // namespace

int BenchMain(int argc, char** argv) {
  CLI::App app{"Optimal departure time on the meandering jet, P1, against a brute-force scan"};
  core::DepartureOptions options;
  options.window_begin = 0.0;
  options.window_end = 15.7;  // one period of B(t) (2 pi / omega)
  options.step = 1.0;
  options.time_tolerance = 0.02;
  options.max_refine_evaluations = 14;
  options.refine_candidates = 2;
  double grid = 0.4;
  double brute_step = 0.05;
  int threads = 2;
  int repeat = 5;
  bool json = false;
  app.add_option("--step", options.step, "Sample step of the optimizer")
      ->check(CLI::PositiveNumber);
  app.add_option("--tolerance", options.time_tolerance, "Brent's tolerance on the departure time")
      ->check(CLI::PositiveNumber);
  app.add_option("--budget", options.max_refine_evaluations, "Brent's evaluations, all brackets")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--candidates", options.refine_candidates, "Brackets refined concurrently")
      ->check(CLI::PositiveNumber);
  app.add_option("--threads", threads, "Threads of the parallel runs (the caller included)")
      ->check(CLI::PositiveNumber);
  app.add_option("--brute-step", brute_step, "Step of the brute-force scan")
      ->check(CLI::PositiveNumber);
  app.add_option("--grid", grid, "Grid spacing of the planner")->check(CLI::PositiveNumber);
  AddRepeatOption(app, repeat, "Timed optimizer runs at each thread count");
  AddJsonFlag(app, json, "Print one JSON object instead of text");
  CLI11_PARSE(app, argc, argv);

  const core::MeanderingJet jet;
  core::Result<core::GridGraph> graph = core::GridGraph::Create(jet.Domain(), grid, kSectors);
  if (!graph.ok()) throw std::runtime_error(graph.status().ToString());
  const core::DepartureEvaluator evaluate = JetEvaluator(jet, *graph);

  const Scan brute =
      BruteForce(evaluate, options.window_begin, options.window_end, brute_step, threads);
  std::vector<double> wall_one;
  std::vector<double> wall_many;
  std::vector<double> speedups;
  std::vector<double> cpu_one;
  std::vector<double> cpu_many;
  std::vector<double> balances;
  std::optional<Timed> one;
  std::optional<Timed> many;
  for (int i = 0; i < repeat; ++i) {
    one = Optimize(evaluate, options, 1);
    many = Optimize(evaluate, options, threads);
    if (many->result.best_depart_time != one->result.best_depart_time) {
      throw std::runtime_error("the answers at 1 and N threads differ");
    }
    wall_one.push_back(one->wall_s);
    wall_many.push_back(many->wall_s);
    speedups.push_back(one->wall_s / many->wall_s);
    cpu_one.push_back(one->cpu_s);
    cpu_many.push_back(many->cpu_s);
    balances.push_back(many->balance);
  }
  const core::DepartureResult& best = one->result;
  const double ddepart = best.best_depart_time - brute.best_depart_time;
  const double rel_dtravel = best.best_travel_time / brute.best_travel_time - 1.0;

  if (json) {
    nlohmann::json out = {
        {"case", "P1"},
        {"grid", grid},
        {"window", {options.window_begin, options.window_end}},
        {"threads", threads},
        {"brute_force",
         {{"step", brute_step},
          {"best_depart_time", brute.best_depart_time},
          {"best_travel_time", brute.best_travel_time},
          {"searches", brute.searches},
          {"wall_s", brute.wall_s},
          {"threads", threads}}},
        {"optimizer",
         {{"step", options.step},
          {"time_tolerance", options.time_tolerance},
          {"max_refine_evaluations", options.max_refine_evaluations},
          {"refine_candidates", options.refine_candidates},
          {"best_depart_time", best.best_depart_time},
          {"best_travel_time", best.best_travel_time},
          {"searches", best.searches},
          {"samples", best.samples.size()},
          {"refinements", best.refinements.size()},
          {"wall_s_1_thread", wall_one},
          {"wall_s_n_threads", wall_many},
          {"cpu_s_1_thread", cpu_one},
          {"cpu_s_n_threads", cpu_many},
          {"schedule_balance_n_threads", balances}}},
        {"depart_time_diff", ddepart},
        {"travel_time_rel_diff", rel_dtravel},
        {"search_ratio", static_cast<double>(best.searches) / brute.searches},
        {"speedup", speedups},
        {"speedup_median", Median(speedups)},
    };
    std::cout << out.dump(2) << '\n';
    return 0;
  }
  std::cout << "P1 departure over [" << options.window_begin << ", " << options.window_end
            << "], ZA*TVE, grid " << grid << ", " << kSectors << " sectors\n";
  std::cout << "brute force  step " << brute_step << ": best t0 "
            << Fixed(brute.best_depart_time, 4) << "  T " << Fixed(brute.best_travel_time, 6)
            << "  searches " << brute.searches << "  wall " << Fixed(brute.wall_s, 3) << " s on "
            << threads << " threads\n";
  std::cout << "optimizer    step " << options.step << ", tolerance " << options.time_tolerance
            << ", budget " << options.max_refine_evaluations << ", candidates "
            << options.refine_candidates << ": best t0 " << Fixed(best.best_depart_time, 4)
            << "  T " << Fixed(best.best_travel_time, 6) << "  searches " << best.searches << " ("
            << best.samples.size() << " samples + " << best.refinements.size() << " refinements)\n";
  for (const core::DepartureBracket& b : best.brackets) {
    std::cout << "  bracket [" << Fixed(b.lo, 3) << ", " << Fixed(b.hi, 3)
              << "]  interpolant min t0 " << Fixed(b.interpolant_depart_time, 3) << "  T "
              << Fixed(b.interpolant_travel_time, 6) << "  Brent evaluations " << b.evaluations
              << '\n';
  }
  std::cout << "differences  t0 " << Sci(ddepart, 2, true) << "  T " << Sci(rel_dtravel, 2, true)
            << " relative  searches " << Fixed(100.0 * best.searches / brute.searches, 1)
            << " % of the scan\n";
  std::cout << "wall 1 thread  (s):";
  for (double w : wall_one) std::cout << ' ' << Fixed(w, 3);
  std::cout << "\nwall " << threads << " threads (s):";
  for (double w : wall_many) std::cout << ' ' << Fixed(w, 3);
  std::cout << "\ncpu 1 thread   (s):";
  for (double c : cpu_one) std::cout << ' ' << Fixed(c, 3);
  std::cout << "\ncpu " << threads << " threads  (s):";
  for (double c : cpu_many) std::cout << ' ' << Fixed(c, 3);
  std::cout << "\nschedule balance at " << threads
            << " threads (evaluator time / busiest thread's):";
  for (double b : balances) std::cout << ' ' << Fixed(b, 2);
  std::cout << "\nspeed-up:";
  for (double s : speedups) std::cout << ' ' << Fixed(s, 2);
  std::cout << "  (median " << Fixed(Median(speedups), 2) << ", min "
            << Fixed(*std::min_element(speedups.begin(), speedups.end()), 2) << ", max "
            << Fixed(*std::max_element(speedups.begin(), speedups.end()), 2) << ")\n";
  return 0;
}

}  // namespace zermelo::bench
