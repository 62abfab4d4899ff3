// zermelo-corridor-bench: what the corridor search (core/search/corridor_search.h) saves, and what
// it costs in travel time, against the full fine search.
//
// Not a test: it prints tables for a person to read (release build). On the jet cases P1-P3 of
// DESIGN.md (V 0.5, 3 sectors) at fine grids 0.1 and 0.2 with a coarse grid of 0.4, and on one
// real forecast (wa_RTOFS_global.nc, 1000 m fine, 4000 m coarse) when the file is there. Wall
// times are the best of --repeat runs; counts come from the first.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/field/analytic_fields.h"
#include "core/graph/grid_graph.h"
#include "core/search/corridor_search.h"
#include "core/search/search.h"
#include "tests/bench/bench_main.h"
#include "tests/bench/forecast_setup.h"
#include "tests/bench/text_table.h"
#include "tests/support/jet_cases.h"
#include "tests/support/test_paths.h"

namespace zermelo::bench {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kJetCoarse = 0.4;

// One mission to compare the two searches on.
struct Scenario {
  std::string name;
  core::SearchProblem problem;
  core::SearchOptions options;
  double t_star = kNaN;  // NaN where unknown
  double coarse_spacing = 0.0;
};

struct Row {
  std::string name;
  double grid = kNaN;
  double width = kNaN;
  double t_star = kNaN;
  core::SearchResult full;
  core::CorridorResult corridor;
  double full_wall_s = kNaN;
  double corridor_wall_s = kNaN;
};

double Ratio(double a, double b) {
  return b != 0.0 ? a / b : kNaN;
}
double AsDouble(std::uint64_t n) {
  return static_cast<double>(n);
}

// The best wall time of `repeat` runs of `run` and the result of the first.
template <typename T, typename Run>
std::pair<T, double> Best(int repeat, Run run) {
  std::optional<T> first;
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < repeat; ++i) {
    core::Result<T> r = run();
    if (!r.ok()) throw std::runtime_error(r.status().ToString());
    if (!first) first = *r;
    best = std::min(best, [&] {
      if constexpr (std::is_same_v<T, core::SearchResult>) {
        return r->stats.wall_s;
      } else {
        return r->result.stats.wall_s;
      }
    }());
  }
  return {*first, best};
}

std::vector<Row> RunScenario(const Scenario& s, const std::vector<double>& widths, int repeat) {
  const auto [full, full_wall_s] =
      Best<core::SearchResult>(repeat, [&] { return core::Search(s.problem, s.options); });
  std::vector<Row> rows;
  for (const double width : widths) {
    core::CorridorOptions corridor;
    corridor.width = width;
    corridor.coarse_spacing = s.coarse_spacing;
    const auto [result, wall_s] = Best<core::CorridorResult>(
        repeat, [&] { return core::CorridorSearch(s.problem, s.options, corridor); });
    rows.push_back(
        {s.name, s.problem.graph->spacing(), width, s.t_star, full, result, full_wall_s, wall_s});
  }
  return rows;
}

void PrintRows(const std::string& title, const std::vector<Row>& rows, int t_digits) {
  const auto& r = rows;
  const auto cfc = [](const core::SearchResult& x) {
    return AsDouble(x.stats.cost_function_calls);
  };
  std::vector<TextColumn> columns = {
      {"case", 5, [&](std::size_t i) { return r[i].name; }, true},
      {"grid", 6, [&](std::size_t i) { return Fixed(r[i].grid, r[i].grid >= 100 ? 0 : 2); }},
      {"width", 6, [&](std::size_t i) { return Fixed(r[i].width, r[i].width >= 100 ? 0 : 2); }},
      {"T_full", 10, [&](std::size_t i) { return Fixed(r[i].full.travel_time, t_digits); }},
      {"T_corr", 10,
       [&](std::size_t i) { return Fixed(r[i].corridor.result.travel_time, t_digits); }},
      {"Tc/Tf-1", 9,
       [&](std::size_t i) {
         return Sci(Ratio(r[i].corridor.result.travel_time, r[i].full.travel_time) - 1.0, 1, true);
       }},
      {"Tc/T*", 7,
       [&](std::size_t i) { return Fixed(r[i].corridor.result.travel_time / r[i].t_star, 5); }},
      {"CFC_full", 8,
       [&](std::size_t i) { return std::to_string(r[i].full.stats.cost_function_calls); }},
      {"CFC_crs", 7,
       [&](std::size_t i) {
         return std::to_string(r[i].corridor.coarse.stats.cost_function_calls);
       }},
      {"CFC_fine", 8,
       [&](std::size_t i) {
         return std::to_string(r[i].corridor.result.stats.cost_function_calls -
                               r[i].corridor.coarse.stats.cost_function_calls);
       }},
      {"xCFC", 5,
       [&](std::size_t i) { return Fixed(Ratio(cfc(r[i].corridor.result), cfc(r[i].full)), 3); }},
      {"full_ms", 8, [&](std::size_t i) { return Fixed(1e3 * r[i].full_wall_s, 1); }},
      {"corr_ms", 8, [&](std::size_t i) { return Fixed(1e3 * r[i].corridor_wall_s, 1); }},
      {"xwall", 5,
       [&](std::size_t i) { return Fixed(Ratio(r[i].corridor_wall_s, r[i].full_wall_s), 3); }},
      {"V_full", 7, [&](std::size_t i) { return std::to_string(r[i].corridor.full_vertices); }},
      {"V_box", 7, [&](std::size_t i) { return std::to_string(r[i].corridor.fine_vertices); }},
      {"V_in", 7, [&](std::size_t i) { return std::to_string(r[i].corridor.inside_vertices); }},
      {"fb", 3, [&](std::size_t i) { return std::string(r[i].corridor.fell_back ? "yes" : "no"); }},
  };
  PrintTextTable(title, columns, rows.size());
}

std::vector<Row> JetRows(const std::vector<double>& grids, const std::vector<double>& widths,
                         int repeat) {
  const core::MeanderingJet jet;
  std::vector<Row> rows;
  for (const test_support::JetCase& c : test_support::kJetCases) {
    for (const double grid : grids) {
      core::Result<core::GridGraph> graph = core::GridGraph::Create(jet.Domain(), grid, 3);
      if (!graph.ok()) throw std::runtime_error(graph.status().ToString());
      Scenario s{std::string(c.name), {}, {}, c.t_star, kJetCoarse};
      s.problem.graph = &*graph;
      s.problem.field = &jet;
      s.problem.start = c.start;
      s.problem.goal = c.goal;
      s.problem.depart_time = c.depart_time;
      s.problem.cost.speed = 0.5;
      s.options.method = core::SearchMethod::kZAStarTve;
      for (Row& row : RunScenario(s, widths, repeat)) rows.push_back(std::move(row));
    }
  }
  return rows;
}

std::optional<std::vector<Row>> ForecastRows(const std::string& data_dir, int repeat) {
  const std::string path = data_dir + "/ocean/wa_RTOFS_global.nc";
  if (!std::filesystem::exists(path)) {
    std::cout << "\nSKIPPED: the forecast case: " << path << " is absent\n";
    return std::nullopt;
  }
  bench::ForecastFlags flags;
  flags.forecast = path;
  flags.start = "-125.0,48.0";
  flags.goal = "-124.3,48.3";
  flags.depart = "2024-10-29T00:00:00Z";
  flags.speed = "0.3";
  flags.grid_m = "1000";
  core::Result<bench::ForecastSetup> setup = bench::BuildForecastSetup(flags);
  if (!setup.ok()) throw std::runtime_error(setup.status().ToString());
  Scenario s{"RTOFS", setup->problem, setup->options, kNaN, 4000.0};
  return RunScenario(s, {5000.0, 10000.0}, repeat);
}

}  // namespace

int BenchMain(int argc, char** argv) {
  CLI::App app{"Corridor search against the full fine search (jet P1-P3 and one RTOFS case)"};
  int repeat = 3;
  std::vector<double> grids = {0.1, 0.2};
  std::vector<double> widths = {0.25, 0.5, 1.0, 2.0};
  bool skip_forecast = false;
  std::string data_dir = test_paths::SharedDataDir();
  AddRepeatOption(app, repeat, "Runs per timing; the best is kept");
  app.add_option("--grids", grids, "Fine grid spacings of the jet runs");
  app.add_option("--widths", widths, "Corridor half-widths of the jet runs");
  app.add_flag("--skip-forecast", skip_forecast, "Only the jet cases");
  app.add_option("--data-dir", data_dir, "Folder holding ocean/wa_RTOFS_global.nc");
  CLI11_PARSE(app, argc, argv);

  const std::string best = "best of " + std::to_string(repeat);
  PrintRows("Jet P1-P3, zatve, 3 sectors, V 0.5, coarse 0.4; " + best +
                "; CFC_fine = corridor (and any fallback) CFC; x* = corridor / full",
            JetRows(grids, widths, repeat), 6);
  if (!skip_forecast) {
    if (const std::optional<std::vector<Row>> rows = ForecastRows(data_dir, repeat)) {
      PrintRows(
          "wa_RTOFS_global.nc, (-125.0, 48.0) -> (-124.3, 48.3), 2024-10-29T00Z, V 0.3 m/s, "
          "zatve, 3 sectors, fine 1000 m, coarse 4000 m; T in s; " +
              best,
          *rows, 0);
    }
  }
  return 0;
}

}  // namespace zermelo::bench
