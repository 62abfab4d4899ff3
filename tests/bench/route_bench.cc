// zermelo-route-bench: smoothing and refinement on the meandering-jet cases of DESIGN.md.
//
// Not a test: for each public case it runs ZA*TVE on the reference graph (grid 0.4, 3 sectors,
// speed 0.5), smooths the path (core/route/smoothing.h), refines it (core/route/refinement.h) and
// prints T* (DESIGN.md's table, from optimal control), the three travel times and their ratios to
// T*, the waypoint counts, the legs flown and the wall times (best of --repeat). The refined path
// is also re-flown with the independent integrator of refly.h, so its time is checked twice.
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "core/field/analytic_fields.h"
#include "core/graph/grid_graph.h"
#include "core/route/refinement.h"
#include "core/route/smoothing.h"
#include "core/search/search.h"
#include "tests/bench/bench_main.h"
#include "tests/bench/refly.h"
#include "tests/bench/text_table.h"
#include "tests/support/jet_cases.h"

namespace zermelo::bench {
namespace {

constexpr double kGrid = test_support::kJetGrid;
constexpr int kSectors = test_support::kJetSectors;
constexpr double kSpeed = test_support::kJetSpeed;

using test_support::JetCase;
const std::array<JetCase, 3> kCases = test_support::kJetCases;

struct Row {
  const JetCase* jet_case = nullptr;
  double graph_t = 0.0;
  double smoothed_t = 0.0;
  double refined_t = 0.0;
  double refined_refly_rel = 0.0;  // independent re-flight / refined T - 1
  std::size_t graph_waypoints = 0;
  std::size_t smoothed_waypoints = 0;
  std::size_t refined_waypoints = 0;
  core::SmoothingStats smoothing;
  core::RefinementStats refinement;
  double smoothing_ms = std::numeric_limits<double>::infinity();
  double refinement_ms = std::numeric_limits<double>::infinity();
};

template <typename T>
T Check(core::Result<T> result) {
  if (!result.ok()) throw std::runtime_error(result.status().ToString());
  return std::move(result).value();
}

Row RunCase(const core::MeanderingJet& jet, const JetCase& jet_case,
            const core::RefinementOptions& options, int repeat) {
  const core::GridGraph graph = Check(core::GridGraph::Create(jet.Domain(), kGrid, kSectors));
  core::SearchProblem problem;
  problem.graph = &graph;
  problem.field = &jet;
  problem.start = jet_case.start;
  problem.goal = jet_case.goal;
  problem.depart_time = jet_case.depart_time;
  problem.cost.speed = kSpeed;
  const core::SearchResult found = Check(core::Search(problem, core::SearchOptions{}));
  if (found.outcome != core::SearchOutcome::kReached) throw std::runtime_error("goal not reached");

  core::FlightContext context;
  context.field = &jet;
  context.cost = problem.cost;
  Row row;
  row.jet_case = &jet_case;
  row.graph_t = found.travel_time;
  row.graph_waypoints = found.path.size();
  for (int i = 0; i < repeat; ++i) {
    auto started = std::chrono::steady_clock::now();
    const core::SmoothedPath smoothed = Check(core::SmoothPath(found.path, context));
    row.smoothing_ms = std::min(row.smoothing_ms, MsSince(started));
    started = std::chrono::steady_clock::now();
    const core::RefinedPath refined = Check(core::RefinePath(smoothed.path, context, options));
    row.refinement_ms = std::min(row.refinement_ms, MsSince(started));
    row.smoothed_t = smoothed.path.back().time - jet_case.depart_time;
    row.refined_t = refined.path.back().time - jet_case.depart_time;
    row.smoothed_waypoints = smoothed.path.size();
    row.refined_waypoints = refined.path.size();
    row.smoothing = smoothed.stats;
    row.refinement = refined.stats;
    row.refined_refly_rel =
        (ReflyArrivalTime(jet, refined.path, kSpeed) - jet_case.depart_time) / row.refined_t - 1.0;
  }
  return row;
}

void PrintRows(const std::vector<Row>& rows, const core::RefinementOptions& options, int repeat) {
  const auto cell = [&](auto f) { return [&rows, f](std::size_t r) { return f(rows[r]); }; };
  const auto ratio = [](double t, const Row& row) { return Fixed(t / row.jet_case->t_star, 5); };
  const std::vector<TextColumn> columns = {
      {"case", 5, cell([](const Row& r) { return std::string(r.jet_case->name); }), true},
      {"T*", 10, cell([](const Row& r) { return Fixed(r.jet_case->t_star, 5); })},
      {"graph T", 10, cell([](const Row& r) { return Fixed(r.graph_t, 5); })},
      {"/T*", 8, cell([&](const Row& r) { return ratio(r.graph_t, r); })},
      {"smooth T", 10, cell([](const Row& r) { return Fixed(r.smoothed_t, 5); })},
      {"/T*", 8, cell([&](const Row& r) { return ratio(r.smoothed_t, r); })},
      {"refined T", 10, cell([](const Row& r) { return Fixed(r.refined_t, 5); })},
      {"/T*", 8, cell([&](const Row& r) { return ratio(r.refined_t, r); })},
      {"wp g/s/r", 10, cell([](const Row& r) {
         return std::to_string(r.graph_waypoints) + "/" + std::to_string(r.smoothed_waypoints) +
                "/" + std::to_string(r.refined_waypoints);
       })},
      {"legs s", 7, cell([](const Row& r) { return std::to_string(r.smoothing.legs_flown); })},
      {"legs r", 8, cell([](const Row& r) { return std::to_string(r.refinement.legs_flown); })},
      {"iter", 5, cell([](const Row& r) { return std::to_string(r.refinement.iterations); })},
      {"ms s", 8, cell([](const Row& r) { return Fixed(r.smoothing_ms, 2); })},
      {"ms r", 8, cell([](const Row& r) { return Fixed(r.refinement_ms, 1); })},
      {"refly", 9, cell([](const Row& r) { return Sci(r.refined_refly_rel, 1, true); })},
  };
  PrintTextTable("Smoothing and refinement: zatve, grid 0.4, 3 sectors, V 0.5; max_waypoints " +
                     std::to_string(options.max_waypoints) + ", max_iterations " +
                     std::to_string(options.max_iterations) + ", best of " +
                     std::to_string(repeat) +
                     " (ms); refly = independent re-flight of the refined path / T - 1",
                 columns, rows.size());
}

nlohmann::json RowJson(const Row& r) {
  return {{"case", r.jet_case->name},
          {"t_star", r.jet_case->t_star},
          {"graph_t", r.graph_t},
          {"smoothed_t", r.smoothed_t},
          {"refined_t", r.refined_t},
          {"graph_ratio", r.graph_t / r.jet_case->t_star},
          {"smoothed_ratio", r.smoothed_t / r.jet_case->t_star},
          {"refined_ratio", r.refined_t / r.jet_case->t_star},
          {"refined_refly_rel_diff", r.refined_refly_rel},
          {"graph_waypoints", r.graph_waypoints},
          {"smoothed_waypoints", r.smoothed_waypoints},
          {"refined_waypoints", r.refined_waypoints},
          {"smoothing_passes", r.smoothing.passes},
          {"smoothing_legs_flown", r.smoothing.legs_flown},
          {"smoothing_cmc", r.smoothing.current_model_calls},
          {"refinement_iterations", r.refinement.iterations},
          {"refinement_splits", r.refinement.splits},
          {"refinement_legs_flown", r.refinement.legs_flown},
          {"refinement_cmc", r.refinement.current_model_calls},
          {"smoothing_ms", r.smoothing_ms},
          {"refinement_ms", r.refinement_ms}};
}

}  // namespace

int BenchMain(int argc, char** argv) {
  CLI::App app{"Smoothing and refinement on the meandering-jet cases (DESIGN.md)"};
  core::RefinementOptions options;
  int repeat = 3;
  bool json = false;
  app.add_option("--max-waypoints", options.max_waypoints, "Refinement's waypoint cap");
  app.add_option("--max-iterations", options.max_iterations, "Refinement's iteration cap");
  app.add_option("--relative-tolerance", options.relative_tolerance, "Refinement's stop");
  AddRepeatOption(app, repeat, "Runs per timing; the best is kept");
  AddJsonFlag(app, json, "Print one JSON object instead of the table");
  CLI11_PARSE(app, argc, argv);
  if (core::Status status = options.Validate(); !status.ok()) {
    throw std::runtime_error(status.ToString());
  }
  const core::MeanderingJet jet;
  std::vector<Row> rows;
  rows.reserve(kCases.size());
  for (const JetCase& jet_case : kCases) rows.push_back(RunCase(jet, jet_case, options, repeat));
  if (json) {
    nlohmann::json out = {{"grid", kGrid},
                          {"sectors", kSectors},
                          {"speed", kSpeed},
                          {"max_waypoints", options.max_waypoints},
                          {"max_iterations", options.max_iterations},
                          {"relative_tolerance", options.relative_tolerance},
                          {"repeat", repeat},
                          {"cases", nlohmann::json::array()}};
    for (const Row& row : rows) out["cases"].push_back(RowJson(row));
    std::cout << out.dump(2) << '\n';
  } else {
    PrintRows(rows, options, repeat);
  }
  return 0;
}

}  // namespace zermelo::bench
