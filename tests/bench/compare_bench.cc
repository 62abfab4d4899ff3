// zermelo-compare-bench: what a comparison of models costs against planning them one after the
// other, side by side in one run. The Nordland mission (12.6 E 67.3 N to 13.0 E 67.45 N from
// 2016-02-02T12Z at 0.3 m/s) through Arctic20_1to5Feb_2016.nc and Nordic_subset.nc: the two plans
// in turn on one thread, then CompareModels over a pool (the plans in parallel, plus the four
// re-flights of the matrix). Prints the median wall time of --repeat runs of each, their ratio,
// and the comparison's matrix. Run by hand (release or ci build).
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/common/format.h"
#include "core/common/thread_pool.h"
#include "core/common/utc_time.h"
#include "core/compare/model_comparison.h"
#include "core/forecast/load_forecast.h"
#include "core/mission/mission.h"
#include "tests/bench/bench_main.h"
#include "tests/support/test_paths.h"

namespace zermelo::bench {

int BenchMain(int argc, char** argv) {
  CLI::App app("A comparison of the two Nordland models against their plans in turn");
  int repeat = 5;
  int threads = 2;
  double grid_m = 1000.0;
  std::string data_dir = test_paths::SharedDataDir();
  AddRepeatOption(app, repeat, "runs of each; the median wall time is kept");
  app.add_option("--threads", threads, "the comparison's pool")->check(CLI::Range(1, 64));
  app.add_option("--grid", grid_m, "graph spacing, m");
  app.add_option("--data", data_dir, "the shared data folder");
  CLI11_PARSE(app, argc, argv);

  std::vector<core::MissionRequest> requests;
  for (const char* name : {"Arctic20_1to5Feb_2016", "Nordic_subset"}) {
    const std::string path = data_dir + "/ocean/" + name + ".nc";
    if (!std::filesystem::exists(path)) throw std::runtime_error("no " + path);
    const core::Result<core::ForecastGrid> grid = core::LoadForecast(path);
    if (!grid.ok()) throw std::runtime_error(grid.status().ToString());
    core::MissionRequest request;
    request.source = core::ForecastSource{name, *grid, {}};
    request.start = {12.6, 67.3};
    request.goals = {{13.0, 67.45}};
    request.depart_time = *core::ParseRfc3339("2016-02-02T12:00:00Z");
    request.speed = 0.3;
    request.grid_spacing = grid_m;
    requests.push_back(std::move(request));
  }
  const std::vector<core::Result<core::MissionRequest>> compared(requests.begin(), requests.end());
  core::ThreadPool pool(threads);

  std::vector<double> in_turn;
  std::vector<double> together;
  std::vector<std::vector<double>> each(requests.size());
  core::ModelComparison last;
  for (int r = 0; r < repeat; ++r) {
    Clock::time_point start = Clock::now();
    for (std::size_t k = 0; k < requests.size(); ++k) {
      const Clock::time_point one = Clock::now();
      const core::Result<core::MissionResult> result = core::PlanMission(requests[k]);
      if (!result.ok()) throw std::runtime_error(result.status().ToString());
      each[k].push_back(SecondsSince(one));
    }
    in_turn.push_back(SecondsSince(start));
    start = Clock::now();
    last = core::CompareModels(compared, &pool);
    together.push_back(SecondsSince(start));
  }
  const double a = Median(in_turn);
  const double b = Median(together);
  std::cout << BuildDescription() << "; grid " << grid_m << " m, pool of " << threads
            << ", median of " << repeat << " runs\n"
            << "two plans in turn: " << core::FormatNumber(a) << " s (each "
            << core::FormatNumber(Median(each[0])) << " s and "
            << core::FormatNumber(Median(each[1])) << " s)\n"
            << "compare (both plans on the pool + 4 re-flights): " << core::FormatNumber(b)
            << " s, x" << core::FormatNumber(b / a) << " of the plans in turn\n";
  for (std::size_t i = 0; i < last.models.size(); ++i) {
    const core::Result<core::MissionResult>& model = last.models[i];
    if (!model.ok()) {
      std::cout << "model " << i << ": " << model.status().ToString() << "\n";
      continue;
    }
    std::cout << model->plan.field << ": " << core::MissionOutcomeName(model->outcome)
              << ", travel " << core::FormatFixed(model->plan.travel_time / 3600.0, 3)
              << " h; re-flown through";
    for (std::size_t j = 0; j < last.matrix[i].size(); ++j) {
      const core::RouteFlight& flight = last.matrix[i][j];
      std::cout << " [" << j << "] "
                << (flight.arrival ? core::FormatFixed(
                                         (*flight.arrival - model->plan.depart_time) / 3600.0, 3) +
                                         " h"
                                   : "cannot fly: " + flight.cannot_fly);
    }
    std::cout << "\n";
  }
  return 0;
}

}  // namespace zermelo::bench
