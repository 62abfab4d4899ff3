// zermelo-keep-out-bench: what keep-out zones cost a plan, side by side in one run. The same
// mission through wa_RTOFS_global.nc (smoothed; --refine refines too) with no zones, with zones
// away from the route (the cost of checking every edge against them), with a detailed zone of many
// vertices, and with a zone across the straight start-goal line (checking plus the detour). Prints
// the median wall time of --repeat runs per case and its ratio to the case without zones, with the
// settled vertices and the plan's travel time. Run by hand (release or ci build).
#include <cmath>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/common/format.h"
#include "core/forecast/load_forecast.h"
#include "core/mission/mission.h"
#include "tests/bench/bench_main.h"
#include "tests/support/test_paths.h"

namespace zermelo::bench {
namespace {

using core::KeepOutZone;
using core::Vec2;

// A regular polygon of `n` vertices round `centre`, radius in degrees (lon scaled by 1/cos lat).
KeepOutZone Circle(const Vec2& centre, double radius_deg, int n, std::string name) {
  core::ZoneRing ring;
  const double lon_scale = 1.0 / std::cos(centre.y() * std::numbers::pi / 180.0);
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * std::numbers::pi * i / n;
    ring.emplace_back(centre.x() + radius_deg * lon_scale * std::cos(a),
                      centre.y() + radius_deg * std::sin(a));
  }
  ring.push_back(ring.front());
  return {std::move(name), {core::ZonePolygon{{ring}}}};
}

struct Case {
  std::string name;
  std::vector<KeepOutZone> zones;
};

}  // namespace

int BenchMain(int argc, char** argv) {
  CLI::App app("What keep-out zones cost a plan through wa_RTOFS_global.nc, side by side");
  int repeat = 3;
  double grid_m = 4000.0;
  std::string data_dir = test_paths::SharedDataDir();
  AddRepeatOption(app, repeat, "runs per case; the median wall time is kept");
  bool refine = false;
  app.add_option("--grid", grid_m, "graph spacing, m");
  app.add_flag("--refine", refine, "refine the plans too (slow; see above)");
  app.add_option("--data", data_dir, "the shared data folder");
  CLI11_PARSE(app, argc, argv);
  const std::string path = data_dir + "/ocean/wa_RTOFS_global.nc";
  if (!std::filesystem::exists(path)) throw std::runtime_error("no " + path);
  const core::Result<core::ForecastGrid> grid = core::LoadForecast(path);
  if (!grid.ok()) throw std::runtime_error(grid.status().ToString());

  core::MissionRequest base;
  base.source = core::ForecastSource{"wa_RTOFS_global.nc", *grid, {}};
  base.start = {-125.6, 47.1};
  base.goals = {{-125.0, 48.35}};
  base.speed = 0.4;
  base.grid_spacing = grid_m;
  base.beyond_forecast = core::BeyondForecast::kHoldLast;
  // --refine adds the refinement, whose optimal-control solve dominates and varies (a first
  // refined run of this bench spent over 15 CPU minutes in it): off, the figure is the graph
  // search and smoothing, which the zones' edge checks load.
  base.refine = refine;

  std::vector<Case> cases;
  cases.push_back({"no zones", {}});
  Case away{"8 zones off the route (12 vertices each)", {}};
  for (int i = 0; i < 8; ++i) {
    away.zones.push_back(Circle({-126.4 + 0.1 * i, 46.8 + 0.3 * i}, 0.04, 12, "a"));
  }
  cases.push_back(away);
  cases.push_back(
      {"1 zone off the route, 5000 vertices", {Circle({-126.2, 48.9}, 0.2, 5000, "detailed")}});
  const Vec2 mid = 0.5 * (base.start + base.goals[0]);
  cases.push_back(
      {"1 zone across the straight line (64 vertices)", {Circle(mid, 0.1, 64, "across")}});

  std::cout << BuildDescription() << "; grid " << grid_m << " m, median of " << repeat << " runs\n";
  double baseline_s = 0.0;
  for (const Case& c : cases) {
    core::MissionRequest request = base;
    request.keep_out = c.zones;
    std::vector<double> seconds;
    core::MissionResult last;
    for (int r = 0; r < repeat; ++r) {
      const Clock::time_point start = Clock::now();
      core::Result<core::MissionResult> result = core::PlanMission(request);
      seconds.push_back(SecondsSince(start));
      if (!result.ok()) throw std::runtime_error(c.name + ": " + result.status().ToString());
      last = std::move(result).value();
    }
    const double median = Median(seconds);
    if (c.zones.empty()) baseline_s = median;
    std::cout << c.name << ": " << core::FormatNumber(median) << " s, x"
              << core::FormatNumber(median / baseline_s) << " of no zones; "
              << core::MissionOutcomeName(last.outcome) << ", " << last.plan.stats.settled_vertices
              << " settled, travel time " << core::FormatNumber(last.plan.travel_time / 3600.0)
              << " h\n";
  }
  return 0;
}

}  // namespace zermelo::bench
