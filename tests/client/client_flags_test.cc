#include "client/client_flags.h"

#include <chrono>
#include <cstdint>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "client/exit_codes.h"

namespace zermelo::client {
namespace {

namespace v1 = zermelo::v1;

// Parses `args` as the plan subcommand's flags (CLI11 wants them reversed); without --forecast,
// the flags name the analytic jet.
PlanFlags ParsePlan(std::vector<std::string> args) {
  CLI::App app;
  PlanFlags flags;
  AddPlanFlags(&app, &flags);
  std::vector<std::string> reversed(args.rbegin(), args.rend());
  app.parse(reversed);
  if (app.count("--forecast") == 0) flags.forecast = "jet";
  return flags;
}

// The UsageError's message, or "" when none was thrown.
template <typename F>
std::string UsageMessage(F&& build) {
  try {
    build();
  } catch (const UsageError& error) {
    return error.what();
  }
  return "";
}

TEST(MissionFlagsTest, GriddedForecastSendsGeoAndUtc) {
  const PlanFlags flags = ParsePlan({"--forecast",
                                     "wcofs",
                                     "--start",
                                     "-124.5,48.25",
                                     "--goal",
                                     "-124,48.5",
                                     "--goal",
                                     "-123.5,48.75",
                                     "--depart",
                                     "2024-10-29T00:00:00Z",
                                     "--speed",
                                     "0.35",
                                     "--dive-to",
                                     "200",
                                     "--climb-to",
                                     "5",
                                     "--grid-m",
                                     "1500",
                                     "--sectors",
                                     "2",
                                     "--method",
                                     "atve",
                                     "--path",
                                     "refine",
                                     "--corridor-m",
                                     "20000",
                                     "--beyond-forecast",
                                     "hold-last",
                                     "--interp",
                                     "bicubic,akima,cubic",
                                     "--title",
                                     "run 7"});
  const v1::MissionRequest request = BuildMissionRequest(flags, FieldKind::kGridded, std::nullopt);
  EXPECT_EQ(request.forecast_id(), "wcofs");
  ASSERT_TRUE(request.start().has_geo());
  EXPECT_EQ(request.start().geo().lon_deg(), -124.5);
  EXPECT_EQ(request.start().geo().lat_deg(), 48.25);
  ASSERT_EQ(request.goals_size(), 2);
  EXPECT_EQ(request.goals(1).geo().lon_deg(), -123.5);
  EXPECT_EQ(request.goals(1).geo().lat_deg(), 48.75);
  ASSERT_TRUE(request.depart().has_utc());
  EXPECT_EQ(request.depart().utc().seconds(), 1730160000);
  EXPECT_EQ(request.speed_mps(), 0.35);
  EXPECT_EQ(request.dive().dive_to_m(), 200.0);
  EXPECT_EQ(request.dive().climb_to_m(), 5.0);
  EXPECT_EQ(request.grid_spacing_m(), 1500.0);
  EXPECT_EQ(request.sectors(), 2);
  EXPECT_EQ(request.method(), v1::SEARCH_METHOD_ASTAR_TVE);
  EXPECT_EQ(request.path(), v1::PATH_QUALITY_REFINED);
  EXPECT_EQ(request.corridor_width_m(), 20000.0);
  EXPECT_EQ(request.beyond_forecast(), v1::BEYOND_FORECAST_HOLD_LAST);
  EXPECT_EQ(request.interpolation().space(), v1::SPACE_SCHEME_BICUBIC);
  EXPECT_EQ(request.interpolation().depth(), v1::AXIS_SCHEME_AKIMA);
  EXPECT_EQ(request.interpolation().time(), v1::AXIS_SCHEME_CUBIC);
  EXPECT_EQ(request.title(), "run 7");
  EXPECT_EQ(request.exports_size(), 0);
  EXPECT_FALSE(request.has_goals_goto());
}

TEST(MissionFlagsTest, AnalyticFieldSendsFrameAndFieldTime) {
  const PlanFlags flags =
      ParsePlan({"--start", "1.2,-2", "--goal", "8.8,2", "--depart", "4", "--speed", "1"});
  const v1::MissionRequest request = BuildMissionRequest(flags, FieldKind::kAnalytic, std::nullopt);
  EXPECT_EQ(request.forecast_id(), "jet");
  ASSERT_TRUE(request.start().has_frame());
  EXPECT_EQ(request.start().frame().x(), 1.2);
  EXPECT_EQ(request.start().frame().y(), -2.0);
  ASSERT_TRUE(request.goals(0).has_frame());
  EXPECT_EQ(request.goals(0).frame().x(), 8.8);
  ASSERT_TRUE(request.depart().has_field_time());
  EXPECT_EQ(request.depart().field_time(), 4.0);
  EXPECT_EQ(request.grid_spacing_m(), 0.4);  // the jet's reference grid
  EXPECT_EQ(request.method(), v1::SEARCH_METHOD_UNSPECIFIED);
  EXPECT_FALSE(request.has_dive());
}

TEST(MissionFlagsTest, MethodsAndDefaults) {
  const std::vector<std::pair<std::string, v1::SearchMethod>> methods = {
      {"tve", v1::SEARCH_METHOD_TVE},
      {"itve", v1::SEARCH_METHOD_ITVE},
      {"atve", v1::SEARCH_METHOD_ASTAR_TVE},
      {"ztve", v1::SEARCH_METHOD_ZTVE},
      {"zatve", v1::SEARCH_METHOD_ZASTAR_TVE}};
  for (const auto& [name, method] : methods) {
    const PlanFlags flags = ParsePlan({"--start", "0,0", "--goal", "1,1", "--method", name});
    EXPECT_EQ(BuildMissionRequest(flags, FieldKind::kGridded, std::nullopt).method(), method)
        << name;
  }
  const PlanFlags flags = ParsePlan({"--start", "0,0", "--goal", "1,1"});
  const v1::MissionRequest request = BuildMissionRequest(flags, FieldKind::kGridded, std::nullopt);
  EXPECT_EQ(request.speed_mps(), 0.3);
  EXPECT_EQ(request.grid_spacing_m(), 2000.0);
  EXPECT_FALSE(request.has_depart());
  const v1::MissionRequest jet = BuildMissionRequest(flags, FieldKind::kAnalytic, std::nullopt);
  EXPECT_EQ(jet.speed_mps(), 0.5) << "DESIGN.md's jet benchmark speed";
  EXPECT_EQ(jet.grid_spacing_m(), 0.4);
  EXPECT_EQ(request.sectors(), 0);
}

TEST(MissionFlagsTest, ExportsFollowTheOutputFlags) {
  const PlanFlags flags = ParsePlan({"--start", "0,0", "--goal", "1,1", "-o", "out/goto_l12.ma",
                                     "--svg", "map.svg", "--gpx", "route.gpx"});
  const v1::MissionRequest request = BuildMissionRequest(flags, FieldKind::kGridded, std::nullopt);
  ASSERT_EQ(request.exports_size(), 3);
  EXPECT_EQ(request.exports(0), v1::EXPORT_FORMAT_SLOCUM_GOTO);
  EXPECT_EQ(request.exports(1), v1::EXPORT_FORMAT_GPX);
  EXPECT_EQ(request.exports(2), v1::EXPORT_FORMAT_SVG);
  EXPECT_EQ(request.goto_options().list_number(), 12);  // from the goto_lNN.ma name

  const PlanFlags all =
      ParsePlan({"--start", "0,0", "--goal", "1,1", "-o", "x.ma", "--geojson", "a", "--kml", "b",
                 "--gpx", "c", "--csv", "d", "--targets", "e", "--svg", "f"});
  EXPECT_EQ(BuildMissionRequest(all, FieldKind::kGridded, std::nullopt).exports_size(), 7);
  EXPECT_FALSE(BuildMissionRequest(all, FieldKind::kGridded, std::nullopt).has_goto_options());
}

TEST(MissionFlagsTest, GoalsFileTextGoesToGoalsGoto) {
  const PlanFlags flags = ParsePlan({"--start", "0,0", "--goals-file", "goto_l90.ma"});
  v1::GotoText text;
  text.set_file_name("goto_l90.ma");
  text.set_text("behavior_name=goto_list\n");
  const v1::MissionRequest request = BuildMissionRequest(flags, FieldKind::kGridded, text);
  EXPECT_EQ(request.goals_size(), 0);
  EXPECT_EQ(request.goals_goto().file_name(), "goto_l90.ma");
  EXPECT_EQ(request.goals_goto().text(), "behavior_name=goto_list\n");
  EXPECT_NE(UsageMessage([] {
              (void)ReadGoalsFile("/nonexistent/goto_l90.ma", std::cin);
            }).find("--goals-file: cannot read"),
            std::string::npos);
}

TEST(MissionFlagsTest, KeepOutFilesAreSentAsTheirText) {
  const std::string dir = ::testing::TempDir();
  const std::string lanes = dir + "/lanes.geojson";
  const std::string big = dir + "/big.geojson";
  const std::string text =
      R"({"type": "Polygon", "coordinates": [[[0, 0], [1, 0], [1, 1], [0, 0]]]})";
  std::ofstream(lanes) << text;
  std::ofstream(big) << std::string(kMaxKeepOutFileBytes + 1, ' ');
  const PlanFlags flags =
      ParsePlan({"--start", "0,0", "--goal", "1,1", "--keep-out", lanes, "--keep-out", lanes});
  const v1::MissionRequest request = BuildMissionRequest(flags, FieldKind::kGridded, std::nullopt);
  ASSERT_EQ(request.keep_out_size(), 2);
  EXPECT_EQ(request.keep_out(0).name(), "lanes.geojson");
  EXPECT_EQ(request.keep_out(0).geojson(), text);
  EXPECT_NE(UsageMessage([] {
              (void)ReadKeepOutFile("/nonexistent/z.geojson");
            }).find("--keep-out: cannot read"),
            std::string::npos);
  EXPECT_NE(UsageMessage([&] { (void)ReadKeepOutFile(big); }).find("is larger than 1048576 bytes"),
            std::string::npos);
}

TEST(MissionFlagsTest, BadInputNamesTheFlag) {
  const auto message = [](std::vector<std::string> args, FieldKind kind) {
    const PlanFlags flags = ParsePlan(std::move(args));
    return UsageMessage([&] { (void)BuildMissionRequest(flags, kind, std::nullopt); });
  };
  const FieldKind geo = FieldKind::kGridded;
  EXPECT_EQ(message({"--start", "-124.5;48", "--goal", "1,1"}, geo),
            "--start: '-124.5;48' is not LON,LAT (decimal degrees, DDMM as in goto files, or "
            "4800.000N,12500.000W)");
  EXPECT_EQ(message({"--start", "0,0", "--goal", "1,nan"}, geo),
            "--goal[0]: 'nan' is not a finite number (latitude, degrees)");
  EXPECT_EQ(message({"--start", "0,95", "--goal", "1,1"}, geo),
            "--start: latitude 95 is outside -90..90 degrees");
  EXPECT_EQ(message({"--start", "0,0"}, geo),
            "--goal: give at least one goal (--goal LON,LAT or --goals-file FILE)");
  EXPECT_NE(message({"--start", "0,0", "--goal", "1,1", "--depart", "tomorrow"}, geo)
                .find("--depart: 'tomorrow' is not an RFC 3339 UTC time"),
            std::string::npos);
  EXPECT_NE(message({"--start", "0,0", "--goal", "1,1", "--depart", "2024-10-29T00:00:00Z"},
                    FieldKind::kAnalytic)
                .find("--depart: '2024-10-29T00:00:00Z' is not a number"),
            std::string::npos);
  EXPECT_EQ(message({"--start", "0,0", "--goal", "1,1", "--speed", "0"}, geo),
            "--speed: must be > 0 (m/s through the water), got 0");
  EXPECT_EQ(
      message({"--start", "0,0", "--goal", "1,1", "--dive-to", "10", "--climb-to", "20"}, geo),
      "--climb-to: 20 m must be above --dive-to 10 m");
  EXPECT_NE(message({"--start", "0,0", "--goal", "1,1", "--dive-to", "10"}, FieldKind::kAnalytic)
                .find("--dive-to: forecast 'jet' is analytic"),
            std::string::npos);
  EXPECT_NE(message({"--start", "0,0", "--goal", "1,1", "--method", "dijkstra"}, geo)
                .find("--method: 'dijkstra'"),
            std::string::npos);
  EXPECT_NE(message({"--start", "0,0", "--goal", "1,1", "--interp", "bilinear,quadratic"}, geo)
                .find("--interp: depth scheme 'quadratic'"),
            std::string::npos);
  // Before the forecast's kind is known, either kind of time passes and malformed text fails.
  EXPECT_EQ(message({"--start", "0,0", "--goal", "1,1", "--depart", "4"}, FieldKind::kUnknown), "");
  EXPECT_NE(message({"--start", "0,0", "--goal", "1,1", "--depart", "4x"}, FieldKind::kUnknown),
            "");
}

TEST(MissionFlagsTest, NegativeLongitudeIsAValueNotAFlag) {
  const PlanFlags flags = ParsePlan({"--start", "-124.5,48.25", "--goal", "-124,48"});
  EXPECT_EQ(flags.start, "-124.5,48.25");
  ASSERT_EQ(flags.goals.size(), 1U);
  EXPECT_EQ(flags.goals[0], "-124,48");
}

TEST(MissionFlagsTest, DdmmPositionsAreGeographicAndNowIsTheClock) {
  const v1::Position goto_form =
      ParsePosition("--goal", "-12500.000,4800.000", FieldKind::kUnknown);
  ASSERT_TRUE(goto_form.has_geo());
  EXPECT_DOUBLE_EQ(goto_form.geo().lon_deg(), -125.0);
  EXPECT_DOUBLE_EQ(goto_form.geo().lat_deg(), 48.0);
  const v1::Position lettered =
      ParsePosition("--start", "4800.000N,12500.000W", FieldKind::kGridded);
  EXPECT_DOUBLE_EQ(lettered.geo().lon_deg(), -125.0);
  EXPECT_DOUBLE_EQ(lettered.geo().lat_deg(), 48.0);
  // An analytic field's frame has no DDMM: numbers stay X,Y.
  EXPECT_TRUE(ParsePosition("--start", "1200,4800", FieldKind::kAnalytic).has_frame());

  const auto seconds_now = [] {
    return std::chrono::duration_cast<std::chrono::seconds>(
               std::chrono::system_clock::now().time_since_epoch())
        .count();
  };
  const std::int64_t before = seconds_now();
  const v1::Time now = ParseTime("--depart", "now", FieldKind::kGridded);
  const std::int64_t after = seconds_now();
  ASSERT_TRUE(now.has_utc());
  EXPECT_GE(now.utc().seconds(), before);
  EXPECT_LE(now.utc().seconds(), after);
  EXPECT_NE(UsageMessage([] {
              (void)ParseTime("--depart", "now", FieldKind::kAnalytic);
            }).find("'now' is for forecasts in UTC"),
            std::string::npos);
}

TEST(DepartureFlagsTest, WindowAndStep) {
  DepartureFlags flags;
  flags.window = "2024-10-29T00:00:00Z,2024-10-30T00:00:00Z";
  flags.step = "30min";
  flags.sample_grid = "4000";
  const v1::DepartureWindow window = BuildDepartureWindow(flags, FieldKind::kGridded);
  EXPECT_EQ(window.begin().utc().seconds(), 1730160000);
  EXPECT_EQ(window.end().utc().seconds(), 1730160000 + 86400);
  EXPECT_EQ(window.step().duration().seconds(), 1800);
  EXPECT_EQ(window.sample_grid_spacing_m(), 4000.0);

  DepartureFlags analytic;
  analytic.window = "0,6";
  analytic.step = "0.5";
  const v1::DepartureWindow field = BuildDepartureWindow(analytic, FieldKind::kAnalytic);
  EXPECT_EQ(field.end().field_time(), 6.0);
  EXPECT_EQ(field.step().field_time(), 0.5);
  EXPECT_NO_THROW((void)BuildDepartureWindow(analytic, FieldKind::kUnknown));

  DepartureFlags reversed = flags;
  reversed.window = "2024-10-30T00:00:00Z,2024-10-29T00:00:00Z";
  EXPECT_NE(UsageMessage([&] {
              (void)BuildDepartureWindow(reversed, FieldKind::kGridded);
            }).find("--window: END"),
            std::string::npos);
  DepartureFlags bad_step = flags;
  bad_step.step = "soon";
  EXPECT_NE(UsageMessage([&] {
              (void)BuildDepartureWindow(bad_step, FieldKind::kGridded);
            }).find("--step: 'soon' is not a duration"),
            std::string::npos);
}

TEST(SampleFlagsTest, PointsAndLattice) {
  SampleFlags flags;
  flags.forecast = "wcofs";
  flags.points = "-124.5,48.25;-124,48";
  flags.time = "2024-10-29T06:00:00Z";
  flags.depth = "50";
  const v1::SampleCurrentsRequest request = BuildSampleRequest(flags, FieldKind::kGridded);
  ASSERT_EQ(request.points_size(), 2);
  EXPECT_EQ(request.points(1).geo().lon_deg(), -124.0);
  EXPECT_EQ(request.depth_m(), 50.0);
  EXPECT_TRUE(request.time().has_utc());

  SampleFlags lattice;
  lattice.forecast = "wcofs";
  lattice.grid = "-125,-124,48,49,3";
  const v1::SampleCurrentsRequest grid = BuildSampleRequest(lattice, FieldKind::kGridded);
  ASSERT_EQ(grid.points_size(), 9);
  EXPECT_DOUBLE_EQ(grid.points(0).geo().lon_deg(), -125.0);
  EXPECT_DOUBLE_EQ(grid.points(8).geo().lat_deg(), 49.0);
  EXPECT_DOUBLE_EQ(grid.points(4).geo().lon_deg(), -124.5);

  SampleFlags neither;
  neither.forecast = "wcofs";
  EXPECT_NE(UsageMessage([&] { (void)BuildSampleRequest(neither, FieldKind::kGridded); }), "");
  SampleFlags unnamed;
  unnamed.points = "-124.5,48.25";
  EXPECT_EQ(UsageMessage([&] {
              (void)BuildSampleRequest(unnamed, FieldKind::kUnknown);
            }).rfind("--forecast: required", 0),
            0U);
}

TEST(TimeoutFlagTest, DurationsZeroAndDefault) {
  EXPECT_EQ(ParseTimeout("90s", std::nullopt), 90.0);
  EXPECT_EQ(ParseTimeout("", 30.0), 30.0);
  EXPECT_EQ(ParseTimeout("0", 30.0), std::nullopt);
  EXPECT_EQ(ParseTimeout("", std::nullopt), std::nullopt);
  EXPECT_THROW((void)ParseTimeout("-5", std::nullopt), UsageError);
}

}  // namespace
}  // namespace zermelo::client
