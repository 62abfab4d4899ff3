// zermelo-plan's forecast mode end to end in-process: flags -> BuildForecastSetup -> search, on
// the real RTOFS and Arctic files, with two checks that share nothing with the planner:
// - every returned leg, sampled every 1/50 of a grid cell, stays on water nodes of the file's
//   mask, the nearest node found from lon/lat and the file's own axes (not the field's locator);
// - re-flying the waypoints through the field with Boost.Odeint's Dormand-Prince (not core's
//   step-doubling RK4) reproduces every reported arrival time within 1e-3 relative.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include <gtest/gtest.h>

#include "core/common/utc_time.h"
#include "plan/forecast_options.h"
#include "plan/plan_run.h"
#include "tests/bench/refly.h"
#include "tests/support/sanitizers.h"
#include "tests/support/test_paths.h"

namespace zermelo::plan {
namespace {

const std::string kOceanDir = test_paths::SharedDataDir() + "/ocean/";

struct Planned {
  ForecastSetup setup;
  core::SearchResult result;
};

std::optional<Planned> Plan(const ForecastFlags& flags) {
  core::Result<ForecastSetup> setup = BuildForecastSetup(flags);
  EXPECT_TRUE(setup.ok()) << setup.status().ToString();
  if (!setup.ok()) return std::nullopt;
  core::Result<core::SearchResult> result =
      RunSearch(setup->problem, setup->options, setup->timeout_s);
  EXPECT_TRUE(result.ok()) << result.status().ToString();
  if (!result.ok()) return std::nullopt;
  return Planned{std::move(setup).value(), std::move(result).value()};
}

ForecastFlags Flags(const std::string& file, const std::string& start, const std::string& goal) {
  ForecastFlags flags;
  flags.forecast = kOceanDir + file;
  flags.start = start;
  flags.goal = goal;
  return flags;
}

// Every reported arrival against the re-flight, relative to the time since departure.
void ExpectReflyMatches(const Planned& planned) {
  const std::vector<core::PathPoint>& path = planned.result.path;
  ASSERT_GE(path.size(), 2U);
  const double speed = planned.setup.problem.cost.speed;
  const std::vector<double> reflown =
      bench::ReflyArrivalTimes(*planned.setup.field, path, speed, 1e-10);
  double worst = 0.0;
  for (std::size_t n = 1; n < path.size(); ++n) {
    ASSERT_FALSE(std::isnan(reflown[n])) << "leg " << n << " cannot be held when re-flown";
    const double elapsed = path[n].time - path.front().time;
    worst = std::max(worst, std::abs(reflown[n] - path[n].time) / elapsed);
  }
  std::cout << planned.setup.path << ": " << path.size() << " waypoints, travel "
            << planned.result.travel_time / 3600.0 << " h, worst re-flight error " << worst
            << " relative\n";
  EXPECT_LT(worst, 1e-3);
}

TEST(ForecastPlanTest, RtofsRouteStaysOnWaterAndReflies) {
  const std::string file = "wa_RTOFS_global.nc";
  if (!std::filesystem::exists(kOceanDir + file)) GTEST_SKIP() << "no " << kOceanDir << file;
  // Into the Strait of Juan de Fuca: land to the north and south of the route's end.
  ForecastFlags flags = Flags(file, "-125.0,48.0", "-124.3,48.3");
  flags.depart = "2024-10-29T00:00:00Z";
  flags.grid_m = test_support::kSanitized ? "4000" : "2000";  // the flag's default, coarser there
  const std::optional<Planned> planned = Plan(flags);
  ASSERT_TRUE(planned.has_value());
  ASSERT_EQ(planned->result.outcome, core::SearchOutcome::kReached);
  ExpectReflyMatches(*planned);

  // The land check, from the file's data and axes alone.
  const auto& data = *std::get<std::shared_ptr<const core::ForecastData>>(planned->setup.forecast);
  const auto nearest = [](const std::vector<double>& axis, double x) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < axis.size(); ++i) {
      if (std::abs(axis[i] - x) < std::abs(axis[best] - x)) best = i;
    }
    return best;
  };
  const core::LocalFrame& frame = planned->setup.field->frame();
  const double step_m = 6000.0 / 50.0;  // cells are 6-9 km
  std::size_t samples = 0;
  const std::vector<core::PathPoint>& path = planned->result.path;
  for (std::size_t n = 0; n + 1 < path.size(); ++n) {
    const core::Vec2 a = path[n].position;
    const core::Vec2 b = path[n + 1].position;
    const int steps = static_cast<int>(std::ceil((b - a).norm() / step_m));
    for (int s = 0; s <= steps; ++s) {
      const core::LonLat ll = frame.ToGeographic(a + (b - a) * (static_cast<double>(s) / steps));
      const std::size_t i = nearest(data.lon_deg, ll.lon_deg);
      const std::size_t j = nearest(data.lat_deg, ll.lat_deg);
      ASSERT_TRUE(data.IsWater(0, j, i))
          << "leg " << n << " crosses land at " << ll.lon_deg << ", " << ll.lat_deg;
      ++samples;
    }
  }
  EXPECT_GT(samples, 500U);
}

TEST(ForecastPlanTest, ArcticRouteRefliesAtTheSurfaceAndOverADiveBand) {
  const std::string file = "Arctic20_1to5Feb_2016.nc";
  if (!std::filesystem::exists(kOceanDir + file)) GTEST_SKIP() << "no " << kOceanDir << file;
  ForecastFlags flags = Flags(file, "4.5,70.5", "3,70");
  flags.grid_m = "4000";
  const std::optional<Planned> surface = Plan(flags);
  ASSERT_TRUE(surface.has_value());
  ASSERT_EQ(surface->result.outcome, core::SearchOutcome::kReached);
  ExpectReflyMatches(*surface);
  flags.dive_to = "500";
  const std::optional<Planned> dive = Plan(flags);
  ASSERT_TRUE(dive.has_value());
  ASSERT_EQ(dive->result.outcome, core::SearchOutcome::kReached);
  ExpectReflyMatches(*dive);
  // The band-averaged current differs from the surface one, and so does the plan.
  EXPECT_NE(surface->result.travel_time, dive->result.travel_time);
  EXPECT_EQ(core::DepthLevels(dive->setup.forecast).size(), 1U);
}

TEST(ForecastPlanTest, ClearErrorsForLandOutsideAndTime) {
  const std::string file = "wa_RTOFS_global.nc";
  if (!std::filesystem::exists(kOceanDir + file)) GTEST_SKIP() << "no " << kOceanDir << file;
  const auto error = [&](const ForecastFlags& flags) {
    const core::Result<ForecastSetup> setup = BuildForecastSetup(flags);
    EXPECT_FALSE(setup.ok());
    return setup.ok() ? std::string() : setup.status().message();
  };
  EXPECT_EQ(error(Flags(file, "-123.5,47.6", "-125.5,47.5")),
            "--start: (-123.5, 47.6) is outside the forecast area of wa_RTOFS_global.nc");
  EXPECT_EQ(error(Flags(file, "-125.5,47.5", "-124.8,48.2")),
            "--goal: (-124.8, 48.2) is on land in wa_RTOFS_global.nc");
  ForecastFlags late = Flags(file, "-125.5,47.5", "-125.6,47.7");
  late.depart = "2024-11-06T00:00:00Z";
  EXPECT_EQ(error(late),
            "--depart: 2024-11-06T00:00:00Z is outside the forecast's 2024-10-28T03:00:00Z to "
            "2024-11-05T00:00:00Z");
  ForecastFlags climb = Flags(file, "-125.5,47.5", "-125.6,47.7");
  climb.climb_to = "10";
  EXPECT_EQ(error(climb), "--climb-to: needs --dive-to");
  ForecastFlags missing = Flags("no_such_file.nc", "-125.5,47.5", "-125.6,47.7");
  EXPECT_NE(error(missing).find("--forecast: "), std::string::npos);
}

}  // namespace
}  // namespace zermelo::plan
