// zermelo-cycle-bench: what noticing a replaced forecast file costs a plan, side by side in one
// run. Per plan the server looks its forecast up once: before issue 17 by id alone (Find), now
// with one stat(2) of the file compared with the version loaded (FindCurrent on the fast path,
// Get when it goes through the catalog). Prints ns per lookup of each, --calls of them, beside
// the median wall time of a plan through the same file (the Nordland mission, Nordic_subset.nc,
// smoothed), and what reading the reference time (on the open file) adds to a load. Run by hand
// (release or ci).
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/common/format.h"
#include "core/forecast/load_forecast.h"
#include "core/forecast/nc_file.h"
#include "core/forecast/reference_time.h"
#include "core/mission/mission.h"
#include "server/forecast_cache.h"
#include "tests/bench/bench_main.h"
#include "tests/support/test_paths.h"

namespace zermelo::bench {
namespace {

// ns per call of `lookup`, `calls` times; throws if it ever finds nothing.
template <typename Lookup>
double NsPerCall(int calls, const Lookup& lookup) {
  const Clock::time_point start = Clock::now();
  for (int i = 0; i < calls; ++i) {
    if (!lookup()) throw std::runtime_error("lookup found nothing");
  }
  return SecondsSince(start) * 1e9 / calls;
}

std::string Fixed(double value) {
  return core::FormatFixed(value, value < 10.0 ? 3 : 1);
}

}  // namespace

int BenchMain(int argc, char** argv) {
  CLI::App app("What checking a forecast file's version costs a plan, side by side");
  int repeat = 3;
  int calls = 100000;
  std::string data_dir = test_paths::SharedDataDir();
  AddRepeatOption(app, repeat, "plans and loads; the median is kept");
  app.add_option("--calls", calls, "lookups per case")->check(CLI::PositiveNumber);
  app.add_option("--data", data_dir, "the shared data folder");
  CLI11_PARSE(app, argc, argv);
  const std::filesystem::path path = data_dir + "/ocean/Nordic_subset.nc";
  if (!std::filesystem::exists(path)) throw std::runtime_error("no " + path.string());
  std::cout << BuildDescription() << "; " << calls << " lookups per case, median of " << repeat
            << " plans and loads\n";

  const server::CatalogEntry entry{"Nordic_subset", "Nordic_subset.nc",
                                   std::filesystem::canonical(path), path};
  server::ForecastCache cache(std::size_t{1} << 30);
  const core::Result<server::CacheGetResult> loaded = cache.Get(entry);
  if (!loaded.ok()) throw std::runtime_error(loaded.status().ToString());

  const double find_ns = NsPerCall(calls, [&] { return cache.Find(entry.id) != nullptr; });
  const double current_ns =
      NsPerCall(calls, [&] { return cache.FindCurrent(entry.id) != nullptr; });
  const double get_ns = NsPerCall(calls, [&] { return cache.Get(entry).ok(); });

  core::MissionRequest request;
  request.source = core::ForecastSource{entry.file_name, loaded->forecast->grid, {}};
  request.start = {13.2, 67.3};
  request.goals = {{13.6, 67.6}};
  request.depart_time = 1454414400.0;  // 2016-02-02T12:00:00Z, the file's first step
  request.speed = 0.3;
  request.grid_spacing = 4000.0;
  std::vector<double> plan_s;
  for (int r = 0; r < repeat; ++r) {
    const Clock::time_point start = Clock::now();
    const core::Result<core::MissionResult> result = core::PlanMission(request);
    plan_s.push_back(SecondsSince(start));
    if (!result.ok()) throw std::runtime_error(result.status().ToString());
  }
  const double plan_ns = Median(plan_s) * 1e9;

  std::vector<double> load_s;
  std::vector<double> reference_s;
  for (int r = 0; r < repeat; ++r) {
    Clock::time_point start = Clock::now();
    const core::Result<core::ForecastGrid> grid = core::LoadForecast(path.string());
    load_s.push_back(SecondsSince(start));
    if (!grid.ok()) throw std::runtime_error(grid.status().ToString());
    // As the readers do it: on the file they have open.
    const core::Result<core::NcFile> file = core::NcFile::Open(path.string());
    if (!file.ok()) throw std::runtime_error(file.status().ToString());
    start = Clock::now();
    const core::ReferenceTime reference =
        core::ReadReferenceTime(*file, entry.file_name, core::TimeSteps(*grid).front());
    reference_s.push_back(SecondsSince(start));
    static_cast<void>(reference);
  }

  std::cout << "lookup by id (Find, no check):       " << Fixed(find_ns) << " ns\n"
            << "lookup + stat (FindCurrent):         " << Fixed(current_ns) << " ns, x"
            << Fixed(current_ns / find_ns) << " of Find\n"
            << "Get (stat, then the cache's lock):   " << Fixed(get_ns) << " ns, x"
            << Fixed(get_ns / find_ns) << " of Find\n"
            << "one plan (Nordland, smoothed):       " << Fixed(plan_ns / 1e6)
            << " ms: the check adds " << Fixed((current_ns - find_ns) / plan_ns * 100.0)
            << " % of it\n"
            << "load of Nordic_subset.nc:            " << Fixed(Median(load_s) * 1e3)
            << " ms, of which reading its reference time (attributes, one value) "
            << Fixed(Median(reference_s) * 1e3) << " ms\n";
  return 0;
}

}  // namespace zermelo::bench
