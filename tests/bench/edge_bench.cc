// zermelo-edge-bench: what ending integration steps on a forecast's breaks saves (EdgeCostOptions::
// aim_at_time_breaks and split_at_space_breaks, core/cost/edge_cost.h), on real forecast plans.
//
// Not a test: it prints a table for a person to read (release build). Each case is planned with
// the breaks ignored and with them, alternately, --repeat times each, in one run: this machine's
// absolute times drift, so the ratio of the two best wall times is the figure. Counts (CFC, CMC)
// and travel times come from the first run of each; they do not vary between runs.
#include <algorithm>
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
#include "plan/forecast_options.h"
#include "tests/bench/bench_main.h"
#include "tests/bench/text_table.h"
#include "tests/support/test_paths.h"

namespace zermelo::bench {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Case {
  std::string name;
  plan::ForecastFlags flags;
};

struct Run {
  core::SearchResult result;
  double best_wall_s = std::numeric_limits<double>::infinity();
};

struct Row {
  std::string name;
  Run without;
  Run with;
};

std::vector<Case> Cases(const std::string& ocean_dir) {
  const auto flags = [&](const std::string& file, const std::string& start, const std::string& goal,
                         const std::string& grid_m) {
    plan::ForecastFlags f;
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
  std::vector<TextColumn> columns = {
      {"case", 14, [&](std::size_t i) { return r[i].name; }, true},
      {"CMC/CFC off", 12, [&](std::size_t i) { return Fixed(PerCall(r[i].without.result), 1); }},
      {"CMC/CFC on", 11, [&](std::size_t i) { return Fixed(PerCall(r[i].with.result), 1); }},
      {"CMC on/off", 11,
       [&](std::size_t i) {
         return Fixed(Ratio(static_cast<double>(r[i].with.result.stats.current_model_calls),
                            static_cast<double>(r[i].without.result.stats.current_model_calls)),
                      3);
       }},
      {"T off (s)", 12, [&](std::size_t i) { return Fixed(r[i].without.result.travel_time, 1); }},
      {"T on/off-1", 11,
       [&](std::size_t i) {
         return Sci(Ratio(r[i].with.result.travel_time, r[i].without.result.travel_time) - 1.0, 1,
                    true);
       }},
      {"wall off (s)", 13, [&](std::size_t i) { return Fixed(r[i].without.best_wall_s, 3); }},
      {"wall on (s)", 12, [&](std::size_t i) { return Fixed(r[i].with.best_wall_s, 3); }},
      {"wall on/off", 12,
       [&](std::size_t i) {
         return Fixed(Ratio(r[i].with.best_wall_s, r[i].without.best_wall_s), 3);
       }},
  };
  PrintTextTable(
      "Steps on the forecast's breaks (on) or across them (off); zatve, 3 sectors, V 0.3 "
      "m/s; wall: best of " +
          std::to_string(repeat) + ", alternating",
      columns, rows.size());
}

}  // namespace

int BenchMain(int argc, char** argv) {
  CLI::App app{"Edge integration with and without steps on the forecast's breaks"};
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
    core::Result<plan::ForecastSetup> setup = plan::BuildForecastSetup(c.flags);
    if (!setup.ok()) throw std::runtime_error(c.name + ": " + setup.status().ToString());
    Row row{c.name, {}, {}};
    for (int i = 0; i < repeat; ++i) {
      for (const bool breaks : {false, true}) {
        core::SearchProblem problem = setup->problem;
        problem.cost.aim_at_time_breaks = breaks;
        problem.cost.split_at_space_breaks = breaks;
        core::Result<core::SearchResult> result = core::Search(problem, setup->options);
        if (!result.ok()) throw std::runtime_error(c.name + ": " + result.status().ToString());
        Run& run = breaks ? row.with : row.without;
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
