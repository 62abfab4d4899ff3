// zermelo-refine-bench: how close the refinement comes to the optimal-control optimum T*.
//
// Not a test: for each jet case (DESIGN.md's P1 to P3 and hard cases: a route across the core,
// one climbing into it, starts in current twice the glider's speed) it runs ZA*TVE on the
// reference graph (grid 0.4, 3 sectors, V 0.5), smooths and refines the path, and prints T* (from
// core/control's global shooting, timed separately), the graph, smoothed and refined travel times,
// the refined route re-flown by the independent integrator of refly.h, the optimal-control time
// the refinement reports (where it converged) and the wall times.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "core/control/zermelo_shooting.h"
#include "core/field/analytic_fields.h"
#include "core/graph/grid_graph.h"
#include "core/route/refinement.h"
#include "core/route/smoothing.h"
#include "core/search/search.h"
#include "tests/bench/bench_main.h"
#include "tests/bench/refly.h"
#include "tests/bench/text_table.h"
#include "tests/support/jet_cases.h"
#include "tests/support/jet_hard_cases.h"

namespace zermelo::bench {
namespace {

constexpr double kGrid = test_support::kJetGrid;
constexpr int kSectors = test_support::kJetSectors;
constexpr double kSpeed = test_support::kJetSpeed;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct RefineBenchCase {
  std::string name;
  core::Vec2 start;
  core::Vec2 goal;
  double depart_time = 0.0;
  double t_star = kNaN;  // NaN: solved here by core/control
};

// DESIGN.md's public cases, a few by hand (H1 across the core, H2 climbing into it, H3 starting on
// the core where the current is twice the glider's speed, H4 whose graph search finds no route,
// H5 along the core, H6 from edge to edge), then the generated hard-case set of issue 15
// (tests/support/jet_hard_cases.h, "J<id>", with its T*).
std::vector<RefineBenchCase> RefineBenchCases() {
  std::vector<RefineBenchCase> cases;
  cases.reserve(test_support::kJetCases.size());
  for (const test_support::JetCase& c : test_support::kJetCases) {
    cases.push_back({std::string(c.name), c.start, c.goal, c.depart_time, c.t_star});
  }
  const std::vector<RefineBenchCase> by_hand = {
      {"H1", {3.0, -3.0}, {4.0, 3.0}, 0.0}, {"H2", {2.0, -3.5}, {8.0, 1.085}, 0.0},
      {"H3", {1.0, 0.8}, {5.0, -3.0}, 0.0}, {"H4", {9.0, 2.5}, {1.0, -1.0}, 6.0},
      {"H5", {0.5, 1.2}, {9.5, 1.0}, 10.0}, {"H6", {5.0, -3.8}, {5.5, 3.8}, 3.0},
  };
  cases.insert(cases.end(), by_hand.begin(), by_hand.end());
  for (const test_support::JetHardCase& c : test_support::JetHardCases()) {
    cases.push_back({"J" + std::to_string(c.id), c.start, c.goal, c.depart_time, c.t_star});
  }
  return cases;
}

struct Row {
  RefineBenchCase jet_case;
  double t_star = kNaN;
  double graph_t = kNaN;
  double smoothed_t = kNaN;
  double refined_t = kNaN;
  double refly_t = kNaN;  // the refined route re-flown by refly.h
  double control_t = kNaN;
  std::size_t waypoints = 0;
  std::string method;
  double t_star_ms = kNaN;
  double search_ms = kNaN;
  double refine_ms = kNaN;
};

template <typename T>
T Check(core::Result<T> result) {
  if (!result.ok()) throw std::runtime_error(result.status().ToString());
  return std::move(result).value();
}

Row RunCase(const core::MeanderingJet& jet, const core::GridGraph& graph,
            const RefineBenchCase& jet_case, const core::RefinementOptions& options) {
  Row row;
  row.jet_case = jet_case;
  auto started = Clock::now();
  if (std::isnan(jet_case.t_star)) {
    core::ShootingOptions shooting;
    shooting.speed = kSpeed;
    const core::Result<core::OptimalTrajectory> optimum =
        core::SolveZermelo(jet, jet_case.start, jet_case.goal, jet_case.depart_time, shooting);
    row.t_star_ms = MsSince(started);
    if (optimum.ok()) row.t_star = optimum->travel_time;
  } else {
    row.t_star = jet_case.t_star;
  }
  core::SearchProblem problem;
  problem.graph = &graph;
  problem.field = &jet;
  problem.start = jet_case.start;
  problem.goal = jet_case.goal;
  problem.depart_time = jet_case.depart_time;
  problem.cost.speed = kSpeed;
  started = Clock::now();
  const core::SearchResult found = Check(core::Search(problem, core::SearchOptions{}));
  row.search_ms = MsSince(started);
  if (found.outcome != core::SearchOutcome::kReached) return row;
  row.graph_t = found.travel_time;
  core::FlightContext context;
  context.field = &jet;
  context.cost = problem.cost;
  const core::SmoothedPath smoothed = Check(core::SmoothPath(found.path, context));
  row.smoothed_t = smoothed.path.back().time - jet_case.depart_time;
  started = Clock::now();
  const core::RefinedPath refined = Check(core::RefinePath(smoothed.path, context, options));
  row.refine_ms = MsSince(started);
  row.refined_t = refined.path.back().time - jet_case.depart_time;
  row.refly_t = ReflyArrivalTime(jet, refined.path, kSpeed) - jet_case.depart_time;
  row.waypoints = refined.path.size();
  row.control_t = refined.stats.control_travel_time.value_or(kNaN);
  row.method = std::string(core::ControlSeedName(refined.stats.control));
  return row;
}

std::string Ratio(double t, const Row& row) {
  return Fixed(t / row.t_star, 5);
}

void PrintRows(const std::vector<Row>& rows, const core::RefinementOptions& options) {
  const auto cell = [&](auto f) { return [&rows, f](std::size_t r) { return f(rows[r]); }; };
  const std::vector<TextColumn> columns = {
      {"case", 6, cell([](const Row& r) { return r.jet_case.name; }), true},
      {"T*", 10, cell([](const Row& r) { return Fixed(r.t_star, 5); })},
      {"graph/T*", 9, cell([](const Row& r) { return Ratio(r.graph_t, r); })},
      {"smooth/T*", 10, cell([](const Row& r) { return Ratio(r.smoothed_t, r); })},
      {"refined T", 10, cell([](const Row& r) { return Fixed(r.refined_t, 5); })},
      {"refly/T*", 9, cell([](const Row& r) { return Ratio(r.refly_t, r); })},
      {"ctrl/T*", 9, cell([](const Row& r) { return Ratio(r.control_t, r); })},
      {"wp", 4, cell([](const Row& r) { return std::to_string(r.waypoints); })},
      {"method", 14, cell([](const Row& r) { return r.method; })},
      {"ms T*", 8, cell([](const Row& r) { return Fixed(r.t_star_ms, 0); })},
      {"ms search", 10, cell([](const Row& r) { return Fixed(r.search_ms, 1); })},
      {"ms refine", 10, cell([](const Row& r) { return Fixed(r.refine_ms, 1); })},
  };
  PrintTextTable(
      "Refinement against T*: zatve, grid 0.4, 3 sectors, V 0.5, smoothed; "
      "max_waypoints " +
          std::to_string(options.max_waypoints) +
          "; refly = refined route re-flown by refly.h; ctrl = optimal-control T "
          "the refinement reports",
      columns, rows.size());
  double worst = 0.0;
  double total_ms = 0.0;
  for (const Row& r : rows) {
    worst = std::max(worst, r.refly_t / r.t_star);
    total_ms += r.refine_ms;
  }
  std::cout << "worst refly/T* " << Fixed(worst, 5) << ", refinement wall " << Fixed(total_ms, 0)
            << " ms over " << rows.size() << " cases\n";
}

nlohmann::json RowJson(const Row& r) {
  const auto number = [](double v) { return std::isnan(v) ? nlohmann::json() : nlohmann::json(v); };
  return {{"case", r.jet_case.name},
          {"t_star", number(r.t_star)},
          {"graph_t", number(r.graph_t)},
          {"smoothed_t", number(r.smoothed_t)},
          {"refined_t", number(r.refined_t)},
          {"refly_t", number(r.refly_t)},
          {"control_t", number(r.control_t)},
          {"waypoints", r.waypoints},
          {"method", r.method},
          {"t_star_ms", number(r.t_star_ms)},
          {"search_ms", number(r.search_ms)},
          {"refine_ms", number(r.refine_ms)}};
}

}  // namespace

int BenchMain(int argc, char** argv) {
  CLI::App app{"The refinement against the optimal-control optimum T* on jet cases"};
  core::RefinementOptions options;
  bool json = false;
  std::string only;
  app.add_option("--max-waypoints", options.max_waypoints, "Refinement's waypoint cap");
  app.add_option("--case", only, "Run only the case of this name");
  app.add_option("--optimal-control", options.optimal_control,
                 "Seed a second refinement from the optimal-control trajectory (true/false)");
  AddJsonFlag(app, json, "Print one JSON object instead of the table");
  CLI11_PARSE(app, argc, argv);
  if (core::Status status = options.Validate(); !status.ok()) {
    throw std::runtime_error(status.ToString());
  }
  const core::MeanderingJet jet;
  const core::GridGraph graph = Check(core::GridGraph::Create(jet.Domain(), kGrid, kSectors));
  std::vector<Row> rows;
  for (const RefineBenchCase& c : RefineBenchCases()) {
    if (!only.empty() && c.name != only) continue;
    rows.push_back(RunCase(jet, graph, c, options));
  }
  if (json) {
    nlohmann::json out = {{"grid", kGrid},
                          {"sectors", kSectors},
                          {"speed", kSpeed},
                          {"max_waypoints", options.max_waypoints},
                          {"cases", nlohmann::json::array()}};
    for (const Row& row : rows) out["cases"].push_back(RowJson(row));
    std::cout << out.dump(2) << '\n';
  } else {
    PrintRows(rows, options);
  }
  return 0;
}

}  // namespace zermelo::bench
