// zermelo-hard-bench: the planner on the generated hard-case set of the jet (issue 15).
//
// Not a test: for each case of tests/support/jet_hard_cases.h (seeded, not tuned to) it runs TVE
// and ZA*TVE on the same graph (by default DESIGN.md's reference, grid 0.4, 3 sectors, V 0.5),
// smooths ZA*TVE's path (core/route/smoothing.h) and prints T*, the three travel times and their
// ratios, ZA*TVE's CFC and CMC as fractions of TVE's, the waypoint counts and the wall times; then
// a summary (max ZA*TVE/TVE, mean CFC ratio, max smoothed/graph). Graph and smoothed paths are also
// re-flown with the independent integrator of refly.h ("refly" columns).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/field/analytic_fields.h"
#include "core/graph/grid_graph.h"
#include "core/route/leg_flight.h"
#include "core/route/smoothing.h"
#include "core/search/search.h"
#include "tests/bench/bench_main.h"
#include "tests/bench/refly.h"
#include "tests/bench/text_table.h"
#include "tests/support/jet_hard_cases.h"

namespace zermelo::bench {
namespace {

using test_support::JetHardCase;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Row {
  JetHardCase c;
  bool reached = false;  // TVE reaches the goal on this graph
  double tve_t = kNaN;
  double zatve_t = kNaN;
  double smoothed_t = kNaN;
  double graph_refly_t = kNaN;  // ZA*TVE's path, re-flown independently
  double smoothed_refly_t = kNaN;
  core::SearchStats tve;
  core::SearchStats zatve;
  std::size_t graph_waypoints = 0;
  std::size_t smoothed_waypoints = 0;
  double tve_ms = kInf;
  double zatve_ms = kInf;
  double smoothing_ms = kInf;
};

template <typename T>
T Check(core::Result<T> result) {
  if (!result.ok()) throw std::runtime_error(result.status().ToString());
  return std::move(result).value();
}

Row RunCase(const core::MeanderingJet& jet, const core::GridGraph& graph, const JetHardCase& c,
            const core::SearchOptions& zermelo_options, int repeat) {
  core::SearchProblem problem;
  problem.graph = &graph;
  problem.field = &jet;
  problem.start = c.start;
  problem.goal = c.goal;
  problem.depart_time = c.depart_time;
  problem.cost.speed = test_support::kJetSpeed;
  core::SearchOptions tve_options;
  tve_options.method = core::SearchMethod::kTve;
  Row row;
  row.c = c;
  core::SearchResult tve;
  core::SearchResult zatve;
  for (int i = 0; i < repeat; ++i) {
    auto started = Clock::now();
    tve = Check(core::Search(problem, tve_options));
    row.tve_ms = std::min(row.tve_ms, MsSince(started));
    started = Clock::now();
    zatve = Check(core::Search(problem, zermelo_options));
    row.zatve_ms = std::min(row.zatve_ms, MsSince(started));
  }
  row.tve = tve.stats;
  row.zatve = zatve.stats;
  row.reached = tve.outcome == core::SearchOutcome::kReached;
  if (!row.reached) return row;
  if (zatve.outcome != core::SearchOutcome::kReached) {
    throw std::runtime_error("case " + std::to_string(c.id) + ": zatve missed a goal tve reaches");
  }
  row.tve_t = tve.travel_time;
  row.zatve_t = zatve.travel_time;
  row.graph_waypoints = zatve.path.size();
  row.graph_refly_t = ReflyArrivalTime(jet, zatve.path, problem.cost.speed) - c.depart_time;

  core::FlightContext context;
  context.field = &jet;
  context.cost = problem.cost;
  for (int i = 0; i < repeat; ++i) {
    const auto started = Clock::now();
    const core::SmoothedPath smoothed = Check(core::SmoothPath(zatve.path, context));
    row.smoothing_ms = std::min(row.smoothing_ms, MsSince(started));
    row.smoothed_t = smoothed.path.back().time - c.depart_time;
    row.smoothed_waypoints = smoothed.path.size();
    row.smoothed_refly_t = ReflyArrivalTime(jet, smoothed.path, problem.cost.speed) - c.depart_time;
  }
  return row;
}

double Ratio(std::uint64_t a, std::uint64_t b) {
  return b == 0 ? kNaN : static_cast<double>(a) / static_cast<double>(b);
}

void PrintRows(const std::vector<Row>& rows, const std::string& title) {
  const auto cell = [&](auto f) { return [&rows, f](std::size_t r) { return f(rows[r]); }; };
  const auto flag = [](const JetHardCase& c) {
    return std::string(c.crosses_core ? "X" : "-") + (c.starts_in_strong_current ? "S" : "-");
  };
  const std::vector<TextColumn> columns = {
      {"id", 3, cell([](const Row& r) { return std::to_string(r.c.id); })},
      {"kind", 5, cell([&](const Row& r) { return flag(r.c); })},
      {"T*", 9, cell([](const Row& r) { return Fixed(r.c.t_star, 4); })},
      {"tve/T*", 8, cell([](const Row& r) { return Fixed(r.tve_t / r.c.t_star, 4); })},
      {"za/T*", 8, cell([](const Row& r) { return Fixed(r.zatve_t / r.c.t_star, 4); })},
      {"za/tve", 8, cell([](const Row& r) { return Fixed(r.zatve_t / r.tve_t, 5); })},
      {"sm/T*", 8, cell([](const Row& r) { return Fixed(r.smoothed_t / r.c.t_star, 4); })},
      {"sm/za", 8, cell([](const Row& r) { return Fixed(r.smoothed_t / r.zatve_t, 5); })},
      {"refly", 8,
       cell([](const Row& r) { return Fixed(r.smoothed_refly_t / r.graph_refly_t, 5); })},
      {"wp g/s", 7, cell([](const Row& r) {
         return std::to_string(r.graph_waypoints) + "/" + std::to_string(r.smoothed_waypoints);
       })},
      {"CFC tve", 8, cell([](const Row& r) { return std::to_string(r.tve.cost_function_calls); })},
      {"xCFC", 6, cell([](const Row& r) {
         return Fixed(Ratio(r.zatve.cost_function_calls, r.tve.cost_function_calls), 3);
       })},
      {"xCMC", 6, cell([](const Row& r) {
         return Fixed(Ratio(r.zatve.current_model_calls, r.tve.current_model_calls), 3);
       })},
      {"fb", 3,
       cell([](const Row& r) { return std::string(r.zatve.zermelo_fallback ? "y" : ""); })},
      {"ms tve", 7, cell([](const Row& r) { return Fixed(r.tve_ms, 1); })},
      {"ms za", 7, cell([](const Row& r) { return Fixed(r.zatve_ms, 2); })},
      {"ms sm", 7, cell([](const Row& r) { return r.reached ? Fixed(r.smoothing_ms, 2) : "-"; })},
  };
  PrintTextTable(title, columns, rows.size());
}

void PrintSummary(const std::vector<Row>& rows) {
  double max_za = 0.0;
  int za_over = 0;
  double cfc = 0.0;
  double cmc = 0.0;
  double max_sm = 0.0;
  double max_sm_refly = 0.0;
  int fewer = 0;
  double tve_excess = 0.0;
  double za_excess = 0.0;
  double sm_excess = 0.0;
  double tve_ms = 0.0;
  double za_ms = 0.0;
  double sm_ms = 0.0;
  int n = 0;
  int fallbacks = 0;
  for (const Row& r : rows) {
    if (!r.reached) continue;
    ++n;
    max_za = std::max(max_za, r.zatve_t / r.tve_t);
    za_over += r.zatve_t > 1.005 * r.tve_t ? 1 : 0;
    cfc += Ratio(r.zatve.cost_function_calls, r.tve.cost_function_calls);
    cmc += Ratio(r.zatve.current_model_calls, r.tve.current_model_calls);
    max_sm = std::max(max_sm, r.smoothed_t / r.zatve_t);
    max_sm_refly = std::max(max_sm_refly, r.smoothed_refly_t / r.graph_refly_t);
    fewer += r.smoothed_waypoints < r.graph_waypoints ? 1 : 0;
    tve_excess += r.tve_t / r.c.t_star;
    za_excess += r.zatve_t / r.c.t_star;
    sm_excess += r.smoothed_t / r.c.t_star;
    tve_ms += r.tve_ms;
    za_ms += r.zatve_ms;
    sm_ms += r.smoothing_ms;
    fallbacks += r.zatve.zermelo_fallback ? 1 : 0;
  }
  std::printf("\n%zu cases, %d reached by tve on this graph (the others: no graph route)\n",
              rows.size(), n);
  if (n == 0) return;
  std::printf("max zatve/tve %.5f; cases above 1.005: %d; zatve fallbacks: %d\n", max_za, za_over,
              fallbacks);
  std::printf("mean CFC(zatve)/CFC(tve) %.3f; mean CMC ratio %.3f\n", cfc / n, cmc / n);
  std::printf("max smoothed/graph %.6f (re-flown independently %.6f); fewer waypoints on %d/%d\n",
              max_sm, max_sm_refly, fewer, n);
  std::printf("mean /T*: tve %.4f, zatve %.4f, smoothed %.4f\n", tve_excess / n, za_excess / n,
              sm_excess / n);
  std::printf("wall total (ms): tve %.1f, zatve %.1f, smoothing %.1f\n", tve_ms, za_ms, sm_ms);
}

}  // namespace

int BenchMain(int argc, char** argv) {
  CLI::App app{"The planner on the generated hard-case set of the meandering jet (issue 15)"};
  std::uint64_t seed = test_support::kJetHardCaseSeed;
  int count = test_support::kJetHardCaseCount;
  double grid = 0.4;
  int sectors = 3;
  int repeat = 1;
  core::SearchOptions zermelo_options;
  double half_angle_deg = zermelo_options.zermelo_half_angle_rad * 180.0 / std::numbers::pi;
  app.add_option("--seed", seed, "Seed of the case generator");
  app.add_option("--count", count, "Number of cases")->check(CLI::Range(1, 100000));
  app.add_option("--grid", grid, "Grid spacing")->check(CLI::PositiveNumber);
  app.add_option("--sectors", sectors, "Stencil sectors")->check(CLI::Range(1, 8));
  app.add_option("--half-angle-deg", half_angle_deg, "ZA*TVE's cone half-angle")
      ->check(CLI::Range(1.0, 180.0));
  app.add_option("--widening", zermelo_options.zermelo_widening,
                 "ZA*TVE's cone widening by the current's change along an edge (0: fixed cone)")
      ->check(CLI::Range(0.0, 100.0));
  app.add_option("--open-terminals", zermelo_options.zermelo_open_terminals,
                 "ZA*TVE: half-plane after the first edge, no pruning into the goal's stencil "
                 "(true/false)");
  AddRepeatOption(app, repeat, "Runs per timing; the best is kept");
  CLI11_PARSE(app, argc, argv);
  zermelo_options.zermelo_half_angle_rad = half_angle_deg * std::numbers::pi / 180.0;

  const auto started = Clock::now();
  test_support::JetHardCaseRejects rejects;
  const std::vector<JetHardCase> cases =
      Check(test_support::GenerateJetHardCases(seed, count, &rejects));
  std::printf(
      "%d cases from seed %llu in %.1f s (T* by SolveZermelo); rejected draws: %d "
      "unreachable, %d optimum outside the inset domain\n",
      count, static_cast<unsigned long long>(seed), MsSince(started) / 1000.0, rejects.unreachable,
      rejects.leaves_domain);

  const core::MeanderingJet jet;
  const core::GridGraph graph = Check(core::GridGraph::Create(jet.Domain(), grid, sectors));
  std::vector<Row> rows;
  rows.reserve(cases.size());
  for (const JetHardCase& c : cases) {
    rows.push_back(RunCase(jet, graph, c, zermelo_options, repeat));
  }
  PrintRows(rows, "Hard jet cases: tve and zatve (half-angle " + Fixed(half_angle_deg, 1) +
                      " deg, widening " + Fixed(zermelo_options.zermelo_widening, 2) +
                      ", open terminals " +
                      (zermelo_options.zermelo_open_terminals ? "on" : "off") + "), grid " +
                      Fixed(grid, 3) + ", " + std::to_string(sectors) +
                      " sectors, V 0.5; smoothing of zatve's path; kind X = crosses the core, "
                      "S = |w(start)| >= 2 V; refly = smoothed / graph, both re-flown by refly.h; "
                      "xCFC, xCMC = zatve / tve; fb = zatve fell back to the unpruned search; "
                      "best of " +
                      std::to_string(repeat) + " (ms)");
  PrintSummary(rows);
  return 0;
}

}  // namespace zermelo::bench
