// zermelo-edge-bench: what ending integration steps on a forecast's breaks (EdgeCostOptions::
// aim_at_time_breaks and split_at_space_breaks), integrating in time where the glider barely
// makes way (creep_in_time) and Butcher's fifth-order steps with an embedded Simpson estimate after
// an edge's first step (embedded_pair, core/cost/edge_cost.h) save, on real forecast plans.
//
// Not a test: it prints a table for a person to read (release build). Each case is planned four
// ways, alternately, --repeat times each, in one run: step doubling across the breaks and no
// creeping (the paper's step-size control), on the breaks, on the breaks with creeping, and all
// three with Butcher's steps and midpoint aims at time breaks (the default). This machine's
// absolute times drift, so the ratios of the best wall times are the figures. Counts (CFC, CMC) and
// travel times come from the first run of each; they do not vary between runs.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/search/search.h"
#include "tests/bench/bench_main.h"
#include "tests/bench/forecast_setup.h"
#include "tests/bench/text_table.h"
#include "tests/support/test_paths.h"

namespace zermelo::bench {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Case {
  std::string name;
  bench::ForecastFlags flags;
};

struct Run {
  core::SearchResult result;
  double best_wall_s = std::numeric_limits<double>::infinity();
};

// The variants compared, in the order they run.
struct Variant {
  bool breaks;
  bool creep;
  bool embedded;
};
constexpr std::array<Variant, 4> kVariants = {
    {{false, false, false}, {true, false, false}, {true, true, false}, {true, true, true}}};
constexpr std::size_t kAcross = 0;
constexpr std::size_t kBreaks = 1;
constexpr std::size_t kCreep = 2;
constexpr std::size_t kEmbedded = 3;

struct Row {
  std::string name;
  std::array<Run, kVariants.size()> runs;
};

std::vector<Case> Cases(const std::string& ocean_dir) {
  const auto flags = [&](const std::string& file, const std::string& start, const std::string& goal,
                         const std::string& grid_m) {
    bench::ForecastFlags f;
    f.forecast = ocean_dir + "/" + file;
    f.start = start;
    f.goal = goal;
    f.grid_m = grid_m;
    return f;
  };
  std::vector<Case> cases;
  // The README's RTOFS plan, and the same at twice the resolution.
  Case rtofs{"RTOFS 2 km", flags("wa_RTOFS_global.nc", "-125.0,48.0", "-124.3,48.3", "2000")};
  rtofs.flags.depart = "2024-10-29T00:00:00Z";
  cases.push_back(rtofs);
  rtofs.name = "RTOFS 1 km";
  rtofs.flags.grid_m = "1000";
  cases.push_back(rtofs);
  // The README's Arctic plan: dive-band averaged currents of a 20 km model.
  Case arctic{"Arctic20 4 km", flags("Arctic20_1to5Feb_2016.nc", "4.5,70.5", "3,70", "4000")};
  arctic.flags.dive_to = "500";
  cases.push_back(arctic);
  return cases;
}

double Ratio(double a, double b) {
  return b != 0.0 ? a / b : kNaN;
}

double PerCall(const core::SearchResult& r) {
  return Ratio(static_cast<double>(r.stats.current_model_calls),
               static_cast<double>(r.stats.cost_function_calls));
}

void PrintRows(const std::vector<Row>& rows, int repeat) {
  const auto& r = rows;
  const auto per_call = [&](std::size_t variant) {
    return [&r, variant](std::size_t i) { return Fixed(PerCall(r[i].runs[variant].result), 1); };
  };
  const auto time_ratio = [&](std::size_t variant) {
    return [&r, variant](std::size_t i) {
      return Sci(
          Ratio(r[i].runs[variant].result.travel_time, r[i].runs[kAcross].result.travel_time) - 1.0,
          1, true);
    };
  };
  const auto wall_ratio = [&](std::size_t variant) {
    return [&r, variant](std::size_t i) {
      return Fixed(Ratio(r[i].runs[variant].best_wall_s, r[i].runs[kAcross].best_wall_s), 3);
    };
  };
  std::vector<TextColumn> columns = {
      {"case", 14, [&](std::size_t i) { return r[i].name; }, true},
      {"CMC/CFC across", 15, per_call(kAcross)},
      {"breaks", 7, per_call(kBreaks)},
      {"+creep", 7, per_call(kCreep)},
      {"+Butcher", 9, per_call(kEmbedded)},
      {"T across (s)", 13,
       [&](std::size_t i) { return Fixed(r[i].runs[kAcross].result.travel_time, 1); }},
      {"T breaks/across-1", 18, time_ratio(kBreaks)},
      {"+creep", 9, time_ratio(kCreep)},
      {"+Butcher", 9, time_ratio(kEmbedded)},
      {"wall across (s)", 16,
       [&](std::size_t i) { return Fixed(r[i].runs[kAcross].best_wall_s, 3); }},
      {"wall breaks/across", 19, wall_ratio(kBreaks)},
      {"+creep", 7, wall_ratio(kCreep)},
      {"+Butcher", 9, wall_ratio(kEmbedded)},
      {"Butcher/creep", 14,
       [&](std::size_t i) {
         return Fixed(Ratio(r[i].runs[kEmbedded].best_wall_s, r[i].runs[kCreep].best_wall_s), 3);
       }},
  };
  PrintTextTable(
      "Step doubling across the forecast's breaks, on them, on them creeping in time where slow, "
      "and all that with Butcher's steps; "
      "zatve, 3 sectors, V 0.3 m/s; wall: best of " +
          std::to_string(repeat) + ", alternating",
      columns, rows.size());
}

}  // namespace

int BenchMain(int argc, char** argv) {
  CLI::App app{
      "Edge integration across the forecast's breaks, on them, creeping in time, with Butcher's "
      "pair"};
  int repeat = 5;
  std::string data_dir = test_paths::SharedDataDir();
  AddRepeatOption(app, repeat, "Runs of each variant; the best wall time is kept");
  app.add_option("--data-dir", data_dir, "Folder holding ocean/*.nc");
  CLI11_PARSE(app, argc, argv);

  std::vector<Row> rows;
  for (const Case& c : Cases(data_dir + "/ocean")) {
    if (!std::filesystem::exists(c.flags.forecast)) {
      std::cout << "SKIPPED " << c.name << ": " << c.flags.forecast << " is absent\n";
      continue;
    }
    core::Result<bench::ForecastSetup> setup = bench::BuildForecastSetup(c.flags);
    if (!setup.ok()) throw std::runtime_error(c.name + ": " + setup.status().ToString());
    Row row{c.name, {}};
    for (int i = 0; i < repeat; ++i) {
      for (std::size_t v = 0; v < kVariants.size(); ++v) {
        core::SearchProblem problem = setup->problem;
        problem.cost.aim_at_time_breaks = kVariants[v].breaks;
        problem.cost.split_at_space_breaks = kVariants[v].breaks;
        problem.cost.creep_in_time = kVariants[v].creep;
        problem.cost.embedded_pair = kVariants[v].embedded;
        core::Result<core::SearchResult> result = core::Search(problem, setup->options);
        if (!result.ok()) throw std::runtime_error(c.name + ": " + result.status().ToString());
        Run& run = row.runs[v];
        if (i == 0) run.result = *result;
        run.best_wall_s = std::min(run.best_wall_s, result->stats.wall_s);
      }
    }
    rows.push_back(std::move(row));
  }
  PrintRows(rows, repeat);
  return 0;
}

}  // namespace zermelo::bench
