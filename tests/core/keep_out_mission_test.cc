// Keep-out zones through PlanMission, checked by an independent test of every leg against every
// zone: Boost.Geometry's segment-polygon intersection on the zones as given (planar for the jet;
// lon/lat for a forecast, each leg sampled along its straight line in the mission's azimuthal
// equidistant frame with GeographicLib's own projection), not the planner's R-tree. Seeded random
// zones over DESIGN.md's jet and over the real wa_RTOFS_global.nc; a zone across the straight
// start-goal line; a zone reaching onto land; a zone round the goal (UNREACHABLE, named); a start
// inside a zone (INVALID_ARGUMENT, named); and the SVG map drawing the zones.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <boost/geometry/geometries/segment.hpp>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/field/analytic_fields.h"
#include "core/forecast/load_forecast.h"
#include "core/mission/mission.h"
#include "core/mission/mission_map.h"
#include "ocean_data.h"
#include "tests/support/jet_cases.h"
#include "tests/support/leg_samples.h"
#include "tests/support/sanitizers.h"
#include "tests/support/stopped_mission.h"

namespace zermelo::core {
namespace {

namespace bg = boost::geometry;
using BgPoint = bg::model::d2::point_xy<double>;
using BgPolygon = bg::model::polygon<BgPoint>;
using BgSegment = bg::model::segment<BgPoint>;
using ::testing::HasSubstr;

std::vector<BgPolygon> ToBoost(const KeepOutZone& zone) {
  std::vector<BgPolygon> out;
  for (const ZonePolygon& polygon : zone.polygons) {
    BgPolygon p;
    for (const Vec2& v : polygon.rings[0]) p.outer().emplace_back(v.x(), v.y());
    for (std::size_t r = 1; r < polygon.rings.size(); ++r) {
      p.inners().emplace_back();
      for (const Vec2& v : polygon.rings[r]) p.inners().back().emplace_back(v.x(), v.y());
    }
    bg::correct(p);
    out.push_back(std::move(p));
  }
  return out;
}

// Every leg of the plan clear of every zone; returns how many legs were checked.
std::size_t ExpectLegsOutsideZones(const MissionResult& result,
                                   const std::vector<KeepOutZone>& zones) {
  std::size_t legs = 0;
  for (std::size_t k = 0; k + 1 < result.plan.waypoints.size(); ++k) {
    ++legs;
    for (const auto& [a, b] : test_support::LegPieces(result, k)) {
      const BgSegment segment(BgPoint(a.x(), a.y()), BgPoint(b.x(), b.y()));
      for (const KeepOutZone& zone : zones) {
        for (const BgPolygon& polygon : ToBoost(zone)) {
          EXPECT_FALSE(bg::intersects(segment, polygon))
              << "leg " << k << " enters " << zone.name << " near (" << a.x() << ", " << a.y()
              << ")";
        }
      }
    }
  }
  return legs;
}

bool StraightLineEnters(const Vec2& a, const Vec2& b, const KeepOutZone& zone) {
  const BgSegment segment(BgPoint(a.x(), a.y()), BgPoint(b.x(), b.y()));
  const std::vector<BgPolygon> polygons = ToBoost(zone);
  return std::ranges::any_of(
      polygons, [&](const BgPolygon& polygon) { return bg::intersects(segment, polygon); });
}

// A star-shaped polygon round `centre`: `n` vertices at sorted random angles and radii in
// [0.5, 1] x `radius`, closed.
KeepOutZone StarZone(std::mt19937& rng, const Vec2& centre, double radius, std::string name) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int n = 5 + static_cast<int>(unit(rng) * 8.0);
  std::vector<double> angles;
  angles.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) angles.push_back(2.0 * std::numbers::pi * unit(rng));
  std::sort(angles.begin(), angles.end());
  ZoneRing ring;
  for (const double angle : angles) {
    const double r = radius * (0.5 + 0.5 * unit(rng));
    ring.emplace_back(centre + r * Vec2(std::cos(angle), std::sin(angle)));
  }
  ring.push_back(ring.front());
  return {std::move(name), {ZonePolygon{{ring}}}};
}

KeepOutZone Rectangle(const Vec2& min, const Vec2& max, std::string name) {
  ZoneRing ring{min, {max.x(), min.y()}, max, {min.x(), max.y()}, min};
  return {std::move(name), {ZonePolygon{{ring}}}};
}

TEST(KeepOutMissionTest, SeededRandomZonesOverTheJetAreNeverEntered) {
  std::size_t reached = 0;
  std::size_t legs = 0;
  for (unsigned seed = 1; seed <= 6; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> x(0.5, 9.5);
    std::uniform_real_distribution<double> y(-3.5, 3.5);
    std::uniform_real_distribution<double> size(0.3, 1.0);
    MissionRequest request = test_support::JetP1Mission();
    while (request.keep_out.size() < 4) {
      const Vec2 centre(x(rng), y(rng));
      const double radius = size(rng);
      if ((centre - request.start).norm() < radius + 0.3 ||
          (centre - request.goals[0]).norm() < radius + 0.3) {
        continue;
      }
      request.keep_out.push_back(
          StarZone(rng, centre, radius, "z" + std::to_string(request.keep_out.size())));
    }
    const Result<MissionResult> result = PlanMission(request);
    ASSERT_TRUE(result.ok()) << result.status().ToString();
    if (result->outcome == MissionOutcome::kUnreachable) {
      EXPECT_THAT(result->reason, HasSubstr("keep-out zones")) << "seed " << seed;
      continue;
    }
    ++reached;
    legs += ExpectLegsOutsideZones(*result, request.keep_out);
  }
  EXPECT_GE(reached, 4U);
  std::cout << reached << " of 6 seeded missions reached, " << legs << " legs checked\n";
}

TEST(KeepOutMissionTest, AZoneAcrossTheStraightLineIsGoneRound) {
  MissionRequest request = test_support::JetP1Mission();
  const Vec2 mid = 0.5 * (request.start + request.goals[0]);
  request.keep_out.push_back(Rectangle(mid - Vec2(0.6, 1.2), mid + Vec2(0.6, 1.2), "block"));
  ASSERT_TRUE(StraightLineEnters(request.start, request.goals[0], request.keep_out[0]));
  const Result<MissionResult> result = PlanMission(request);
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  ASSERT_EQ(result->outcome, MissionOutcome::kReached) << result->reason;
  EXPECT_GE(ExpectLegsOutsideZones(*result, request.keep_out), 2U);
  // Going round costs time: never faster than T*, the optimum without the zone.
  EXPECT_GT(result->plan.travel_time, test_support::kJetP1.t_star);

  const Result<std::string> svg = RenderMissionMap(*result);
  ASSERT_TRUE(svg.ok()) << svg.status().ToString();
  EXPECT_THAT(*svg, HasSubstr("<g id=\"keep-out\""));
  EXPECT_THAT(*svg, HasSubstr("<title>block</title>"));
}

TEST(KeepOutMissionTest, AZoneRoundTheGoalIsUnreachableNamingIt) {
  MissionRequest request = test_support::JetP1Mission();
  const Vec2 g = request.goals[0];
  // An annulus: the goal sits in its hole, free water that no leg can reach.
  KeepOutZone ring = Rectangle(g - Vec2(1.0, 1.0), g + Vec2(1.0, 1.0), "fence");
  ring.polygons[0].rings.push_back({g - Vec2(0.5, 0.5), g + Vec2(-0.5, 0.5), g + Vec2(0.5, 0.5),
                                    g + Vec2(0.5, -0.5), g - Vec2(0.5, 0.5)});
  request.keep_out = {Rectangle({0.2, 3.0}, {0.6, 3.5}, "elsewhere"), ring};
  const Result<MissionResult> result = PlanMission(request);
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  EXPECT_EQ(result->outcome, MissionOutcome::kUnreachable);
  EXPECT_THAT(result->reason, HasSubstr("outside the keep-out zones: without them the route "
                                        "would cross 'fence'"));
  EXPECT_THAT(result->reason, ::testing::Not(HasSubstr("elsewhere")));
}

TEST(KeepOutMissionTest, AStartOrGoalInsideAZoneIsRefusedNamingIt) {
  MissionRequest request = test_support::JetP1Mission();
  request.keep_out = {
      Rectangle(request.start - Vec2(0.2, 0.2), request.start + Vec2(0.2, 0.2), "harbour")};
  Result<MissionResult> result = PlanMission(request);
  EXPECT_EQ(result.status().code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(result.status().message(),
              HasSubstr("start: (1.2, -2) is inside the keep-out zone 'harbour'"));
  request.keep_out = {Rectangle(request.goals[0], request.goals[0] + Vec2(0.2, 0.2), "reef")};
  result = PlanMission(request);
  EXPECT_THAT(result.status().message(), HasSubstr("goals[0]: (8.8, 2) is inside the keep-out "
                                                   "zone 'reef'"));  // on its corner
}

// wa_RTOFS_global.nc, off the Washington coast: random zones, one across the straight line and
// one reaching from the sea onto the land east of it, never entered by any leg.
TEST(KeepOutMissionTest, RealForecastRoutesStayOutsideRandomAndCoastalZones) {
  const std::string path = test_util::kOceanDir + "wa_RTOFS_global.nc";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no " << path;
  const Result<ForecastGrid> grid = LoadForecast(path);
  ASSERT_TRUE(grid.ok()) << grid.status().ToString();
  MissionRequest request;
  request.source = ForecastSource{"wa_RTOFS_global.nc", *grid, {}};
  request.start = {-125.6, 47.1};
  request.goals = {{-125.0, 48.35}};
  request.speed = 0.4;
  request.grid_spacing = test_support::SanitizerSpacing(4000.0);
  request.beyond_forecast = BeyondForecast::kHoldLast;
  // Refined in the ci build (8.5 s there). The refinement's optimal-control solve on this forecast
  // ran past 600 s in the asan build (-O0); refined legs with zones are checked there on the jet
  // (SeededRandomZonesOverTheJetAreNeverEntered), smoothed ones here.
  request.refine = !test_support::kSanitized;
  const Vec2 mid = 0.5 * (request.start + request.goals[0]);
  request.keep_out.push_back(Rectangle(mid - Vec2(0.2, 0.08), mid + Vec2(0.2, 0.08), "lane"));
  ASSERT_TRUE(StraightLineEnters(request.start, request.goals[0], request.keep_out[0]));
  request.keep_out.push_back(Rectangle({-124.75, 47.85}, {-123.9, 48.0}, "coastal"));
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> lon(-126.3, -124.5);
  std::uniform_real_distribution<double> lat(46.8, 49.2);
  while (request.keep_out.size() < 6) {
    const Vec2 centre(lon(rng), lat(rng));
    if ((centre - request.start).norm() < 0.25 || (centre - request.goals[0]).norm() < 0.25) {
      continue;
    }
    request.keep_out.push_back(StarZone(rng, centre, 0.12, "r" + std::to_string(rng() % 100)));
  }
  const Result<MissionResult> result = PlanMission(request);
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  ASSERT_EQ(result->outcome, MissionOutcome::kReached) << result->reason;
  // The coastal zone does reach land: its east end is on the land mask.
  const Vec2 east = result->world->frame->ToLocal({-124.0, 47.9});
  EXPECT_TRUE(result->world->land->PointBlocked(east) ||
              !result->world->field->Domain().Contains(east));
  const std::size_t legs = ExpectLegsOutsideZones(*result, request.keep_out);
  EXPECT_GE(legs, 2U);
  std::cout << legs << " legs checked, travel time " << result->plan.travel_time / 3600.0 << " h\n";
}

}  // namespace
}  // namespace zermelo::core
