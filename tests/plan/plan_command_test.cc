// zermelo-plan run in-process (plan/plan_command.h) with the client's mission flags: the plan it
// prints as JSON (the proto's mapping) and as a table, its exit codes, and its one-line errors
// naming the flag or the mission's field. On the jet (DESIGN.md's P1) and real forecasts.
#include "plan/plan_command.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <sstream>
#include <stop_token>
#include <string>
#include <variant>
#include <vector>

#include <gmock/gmock.h>
#include <google/protobuf/util/time_util.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "client/plan_table.h"
#include "core/forecast/load_forecast.h"
#include "mission_cli/mission_flags.h"
#include "plan/exit_codes.h"
#include "plan/local_planner.h"
#include "tests/support/jet_cases.h"
#include "tests/support/sanitizers.h"
#include "tests/support/test_paths.h"

namespace zermelo::plan {
namespace {

namespace v1 = zermelo::v1;
using nlohmann::json;
using ::testing::HasSubstr;
using ::testing::StartsWith;

const std::string kOceanDir = test_paths::SharedDataDir() + "/ocean/";

struct PlanRun {
  int exit_code = -1;
  std::string out;
  std::string err;
};

PlanRun RunPlan(std::vector<std::string> args) {
  args.emplace_back("--quiet");
  std::istringstream in;
  std::ostringstream out;
  std::ostringstream err;
  PlanRun run;
  run.exit_code = RunPlanCommand(args, in, out, err, /*err_is_terminal=*/false);
  run.out = out.str();
  run.err = err.str();
  return run;
}

std::vector<std::string> Jet(std::vector<std::string> more = {}) {
  std::vector<std::string> args = {"--forecast", "jet", "--start", "1.2,-2", "--goal", "8.8,2"};
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

// --json's document; the test fails when the run did not print one.
json Document(const PlanRun& run) {
  EXPECT_TRUE(json::accept(run.out)) << run.out << run.err;
  return json::accept(run.out) ? json::parse(run.out) : json();
}

double FieldTime(const json& time) {
  return time.at("field_time").get<double>();
}
// proto3 JSON leaves out zeros.
double X(const json& waypoint) {
  return waypoint["position"]["frame"].value("x", 0.0);
}
double Y(const json& waypoint) {
  return waypoint["position"]["frame"].value("y", 0.0);
}

TEST(PlanCommandTest, AGraphPlanRunsFromStartToGoalInTime) {
  const PlanRun run = RunPlan(Jet({"--path", "graph", "--json"}));
  ASSERT_EQ(run.exit_code, kExitReached) << run.err;
  const json document = Document(run);
  EXPECT_EQ(document["files_written"], json::array());
  // The flat fields are seconds and UTC: an analytic field has neither.
  EXPECT_TRUE(document["eta_utc"].is_null());
  EXPECT_TRUE(document["travel_time_s"].is_null());
  const json& result = document["result"];
  EXPECT_EQ(result["outcome"], "OUTCOME_REACHED");
  const json& plan = result["plan"];
  EXPECT_EQ(plan["forecast_id"], "jet");
  EXPECT_EQ(plan["speed_mps"], 0.5);  // the analytic default, DESIGN.md's
  const json& waypoints = plan["waypoints"];
  ASSERT_GE(waypoints.size(), 2U);
  EXPECT_EQ(X(waypoints.front()), 1.2);
  EXPECT_EQ(Y(waypoints.front()), -2.0);
  EXPECT_EQ(FieldTime(waypoints.front()["arrival"]), 0.0);
  EXPECT_EQ(X(waypoints.back()), 8.8);
  EXPECT_EQ(Y(waypoints.back()), 2.0);
  EXPECT_TRUE(waypoints.back()["is_goal"].get<bool>());
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    EXPECT_GT(FieldTime(waypoints[i]["arrival"]), FieldTime(waypoints[i - 1]["arrival"])) << i;
  }
  EXPECT_EQ(FieldTime(plan["travel_time"]), FieldTime(waypoints.back()["arrival"]));
  EXPECT_EQ(plan["legs"].size(), waypoints.size() - 1);
  // As searched: the graph's own path, not smoothed.
  EXPECT_EQ(plan["stats"]["graph_waypoints"], std::to_string(waypoints.size()));
  EXPECT_GT(std::stoll(plan["stats"]["cost_function_calls"].get<std::string>()), 0);
  EXPECT_EQ(plan["stats"]["termination"], "TERMINATION_COMPLETED");
}

// The table and the JSON are the client's: the ETA line carries the JSON's travel time.
TEST(PlanCommandTest, TheTableEndsWithTheEtaOfTheSamePlan) {
  const PlanRun table = RunPlan(Jet({"--path", "graph"}));
  ASSERT_EQ(table.exit_code, kExitReached) << table.err;
  const json plan = Document(RunPlan(Jet({"--path", "graph", "--json"})))["result"]["plan"];
  std::ostringstream travel;
  travel.precision(4);
  travel << std::fixed << FieldTime(plan["travel_time"]);
  EXPECT_THAT(table.out, HasSubstr("ETA t=" + travel.str() + " (travel " + travel.str()));
  EXPECT_THAT(table.out, HasSubstr("*\n"));  // the goal's mark
}

// The JSON's doubles are the planner's, to the last bit.
TEST(PlanCommandTest, TheJsonIsThePlannersResultExactly) {
  mission_cli::PlanFlags flags;
  flags.forecast = "jet";
  flags.start = "1.2,-2";
  flags.goals = {"8.8,2"};
  const v1::MissionRequest request =
      mission_cli::BuildMissionRequest(flags, mission_cli::FieldKind::kAnalytic, std::nullopt);
  const core::Result<LocalForecast> jet = OpenLocalForecast("jet", "--forecast");
  ASSERT_TRUE(jet.ok());
  const core::Result<v1::PlanResult> direct = PlanLocally(request, *jet, nullptr, {});
  ASSERT_TRUE(direct.ok()) << direct.status().message();
  const json plan = Document(RunPlan(Jet({"--json"})))["result"]["plan"];
  EXPECT_EQ(FieldTime(plan["travel_time"]), direct->plan().travel_time().field_time());
  ASSERT_EQ(plan["waypoints"].size(), static_cast<std::size_t>(direct->plan().waypoints_size()));
  for (int k = 0; k < direct->plan().waypoints_size(); ++k) {
    const json& w = plan["waypoints"][static_cast<std::size_t>(k)];
    EXPECT_EQ(FieldTime(w["arrival"]), direct->plan().waypoints(k).arrival().field_time()) << k;
    EXPECT_EQ(X(w), direct->plan().waypoints(k).position().frame().x()) << k;
  }
}

TEST(PlanCommandTest, ASmoothedMissionOfTwoLegsVisitsBothGoals) {
  const PlanRun run = RunPlan(Jet({"--goal", "1.2,-2", "--path", "smooth", "--json"}));
  ASSERT_EQ(run.exit_code, kExitReached) << run.err;
  const json document = Document(run);
  const json& plan = document["result"]["plan"];
  const json& waypoints = plan["waypoints"];
  const auto goals = std::count_if(waypoints.begin(), waypoints.end(),
                                   [](const json& w) { return w.value("is_goal", false); });
  EXPECT_EQ(goals, 2);
  EXPECT_EQ(X(waypoints.back()), 1.2);
  EXPECT_EQ(Y(waypoints.back()), -2.0);
  EXPECT_LT(waypoints.size(), std::stoul(plan["stats"]["graph_waypoints"].get<std::string>()));
  EXPECT_LE(FieldTime(plan["travel_time"]), FieldTime(plan["stats"]["graph_travel_time"]) + 1e-9);
  EXPECT_EQ(plan["stats"]["searches"], "2");
}

TEST(PlanCommandTest, ARefinedPlanReachesTheOptimalControlMinimum) {
  const PlanRun run = RunPlan(Jet({"--path", "refine", "--refine-waypoints", "24", "--json"}));
  ASSERT_EQ(run.exit_code, kExitReached) << run.err;
  const json document = Document(run);
  const json& plan = document["result"]["plan"];
  EXPECT_LE(plan["waypoints"].size(), 24U);
  const double refined = FieldTime(plan["travel_time"]);
  EXPECT_GE(refined, test_support::kJetP1.t_star - 1e-6);
  EXPECT_LE(refined, FieldTime(plan["stats"]["smoothed_travel_time"]));
  EXPECT_NEAR(FieldTime(plan["stats"]["optimal_control_travel_time"]), test_support::kJetP1.t_star,
              1e-5);
  const PlanRun table = RunPlan(Jet({"--path", "refine", "--refine-waypoints", "24"}));
  EXPECT_THAT(table.out, HasSubstr("optimal control 8.5181 (seed used)"));
}

TEST(PlanCommandTest, UnreachableHasNoWaypointsAndExitsThree) {
  // Against the jet at a tenth of its speed: no route back to the start.
  const std::vector<std::string> args = {"--forecast", "jet",    "--start", "8.8,2",
                                         "--goal",     "1.2,-2", "--speed", "0.05"};
  std::vector<std::string> with_json = args;
  with_json.emplace_back("--json");
  const PlanRun run = RunPlan(with_json);
  EXPECT_EQ(run.exit_code, kExitUnreachable) << run.err;
  const json document = Document(run);
  const json& result = document["result"];
  EXPECT_EQ(result["outcome"], "OUTCOME_UNREACHABLE");
  EXPECT_THAT(result["reason"].get<std::string>(), HasSubstr("no route reaches goals[0]"));
  EXPECT_FALSE(result["plan"].contains("waypoints"));
  EXPECT_FALSE(result["plan"].contains("legs"));
  EXPECT_TRUE(document["travel_time_s"].is_null());
  EXPECT_THAT(RunPlan(args).out, StartsWith("unreachable: no route reaches goals[0]"));
}

TEST(PlanCommandTest, ATinyTimeoutStopsBeforeAnyRoute) {
  const PlanRun run = RunPlan(Jet({"--timeout", "1e-9", "--json"}));
  EXPECT_EQ(run.exit_code, kExitStopped);
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(run.err, "zermelo-plan: deadline exceeded during the search of leg 1 of 1\n");
}

// Stopped as the refinement began: approximate, where and why, with the route; exit code 6.
TEST(PlanCommandTest, AnApproximatePlanSaysSoAndKeepsItsRoute) {
  mission_cli::PlanFlags flags;
  flags.forecast = "jet";
  flags.start = "1.2,-2";
  flags.goals = {"8.8,2"};
  flags.path = "refine";
  const v1::MissionRequest request =
      mission_cli::BuildMissionRequest(flags, mission_cli::FieldKind::kAnalytic, std::nullopt);
  const core::Result<LocalForecast> jet = OpenLocalForecast("jet", "--forecast");
  ASSERT_TRUE(jet.ok());
  std::stop_source source;
  const core::MissionProgressCallback stop_at_refining = [&](const core::MissionProgress& p) {
    if (p.stage == core::MissionStage::kRefining) source.request_stop();
  };
  const core::Result<v1::PlanResult> result = PlanLocally(
      request, *jet, nullptr, core::StopCondition(source.get_token()), stop_at_refining);
  ASSERT_TRUE(result.ok()) << result.status().message();
  EXPECT_EQ(result->outcome(), v1::OUTCOME_APPROXIMATE);
  EXPECT_EQ(Code(ExitCodeFor(result->outcome())), kExitApproximate);
  EXPECT_EQ(result->plan().stats().termination(), v1::TERMINATION_CANCELLED);
  EXPECT_EQ(result->plan().stats().termination_stage(), v1::STAGE_REFINING);
  ASSERT_GE(result->plan().waypoints_size(), 2);
  EXPECT_TRUE(result->plan().waypoints(result->plan().waypoints_size() - 1).is_goal());
  EXPECT_THAT(client::FormatPlanResult(*result), StartsWith("APPROXIMATE: "));
  EXPECT_THAT(client::FormatPlanResult(*result),
              HasSubstr("; the route found until then (flyable, reaching every goal)\n"));
}

TEST(PlanCommandTest, ExitCodesMapOutcomesAndErrors) {
  // The numbers of `zermelo`'s table (mission_cli/exit_codes.h): one language for scripts.
  EXPECT_EQ(Code(ExitCodeFor(v1::OUTCOME_REACHED)), 0);
  EXPECT_EQ(Code(ExitCodeFor(v1::OUTCOME_UNREACHABLE)), 4);
  EXPECT_EQ(Code(ExitCodeFor(v1::OUTCOME_APPROXIMATE)), 6);
  EXPECT_EQ(Code(ExitCodeFor(v1::OUTCOME_UNSPECIFIED)), 1);
  EXPECT_EQ(Code(ExitCodeFor(core::Status(core::StatusCode::kDeadlineExceeded, "x"))), 5);
  EXPECT_EQ(Code(ExitCodeFor(core::Status(core::StatusCode::kCancelled, "x"))), 5);
  EXPECT_EQ(Code(ExitCodeFor(core::ResourceExhausted("x"))), 5);
  EXPECT_EQ(Code(ExitCodeFor(core::InvalidArgument("x"))), 2);
  EXPECT_EQ(Code(ExitCodeFor(core::OutOfRange("x"))), 2);
  EXPECT_EQ(Code(ExitCodeFor(core::FailedPrecondition("x"))), 2);
  EXPECT_EQ(Code(ExitCodeFor(core::Internal("x"))), 1);
}

// Each bad input: exit 2, nothing on stdout, one line on stderr naming the flag (or, for what only
// the planner can know, the mission's field) and quoting the user's text escaped.
TEST(PlanCommandTest, EveryRejectionIsOneLineNamingItsFlag) {
  struct Case {
    std::vector<std::string> args;
    std::string prefix;
  };
  const std::vector<Case> cases = {
      {Jet({"--grid-m", "0"}), "zermelo-plan: --grid-m: must be > 0"},
      {Jet({"--speed", "-0.5"}), "zermelo-plan: --speed: must be > 0"},
      {Jet({"--sectors", "4"}), "zermelo-plan: --sectors: "},
      {Jet({"--method", "dijkstra"}), "zermelo-plan: --method: 'dijkstra' is not one of"},
      {Jet({"--depart", "yesterday"}), "zermelo-plan: --depart: 'yesterday' is not a number"},
      {Jet({"--refine-waypoints", "300", "--path", "refine"}), "zermelo-plan: --refine-waypoints"},
      {Jet({"--refine-waypoints", "24"}), "zermelo-plan: --refine-waypoints"},
      {Jet({"--corridor-m", "-1"}), "zermelo-plan: --corridor-m: must be > 0"},
      {Jet({"--dive-to", "5"}), "zermelo-plan: --dive-to: forecast 'jet' is analytic"},
      {Jet({"--interp", "bicubic,sideways"}), "zermelo-plan: --interp"},
      {Jet({"--step", "1"}), "zermelo-plan: --step requires --window"},
      {Jet({"--window", "0,6"}), "zermelo-plan: --window requires --step"},
      {Jet({"--window", "5,1", "--step", "1"}), "zermelo-plan: --window: END 1 is before BEGIN 5"},
      {Jet({"--timeout", "soon"}), "zermelo-plan: --timeout: 'soon' is not a duration"},
      {Jet({"--output", "xml"}), "zermelo-plan: --output: 'xml' is not one of table, json, csv"},
      {Jet({"--beyond-forecast", "hold-last"}), "zermelo-plan: beyond_forecast: jet is not"},
      {Jet({"--goto", "goto_l10.ma"}), "zermelo-plan: exports[0]: EXPORT_FORMAT_SLOCUM_GOTO"},
      {{"--forecast", "jet", "--start", "-1,0", "--goal", "8.8,2"},
       "zermelo-plan: start: (-1, 0) is outside the field's domain [0, 10] x [-4, 4]"},
      {{"--forecast", "jet", "--start", "1,2,3", "--goal", "8.8,2"}, "zermelo-plan: --start: "},
      {{"--forecast", "jet", "--start", "1,", "--goal", "8.8,2"}, "zermelo-plan: --start: "},
      {{"--forecast", "jet", "--start", "nan,0", "--goal", "8.8,2"}, "zermelo-plan: --start: "},
      {{"--forecast", "jet", "--start", "1,0", "--goal", "inf,0"}, "zermelo-plan: --goal"},
      {{"--forecast", "jet", "--start", "1,0"}, "zermelo-plan: --goal: give at least one goal"},
      {{"--start", "1,0", "--goal", "2,0"}, "zermelo-plan: --forecast: required"},
      {{"--forecast", "gulfstream", "--start", "1,0", "--goal", "2,0"},
       "zermelo-plan: --forecast: gulfstream: forecast file not found"},
      {{"--forecast", "jet", "--start", "a\nb,0", "--goal", "2,0"}, "zermelo-plan: --start: "},
  };
  for (const Case& c : cases) {
    const PlanRun run = RunPlan(c.args);
    std::string shown;
    for (const std::string& arg : c.args) shown += arg + " ";
    EXPECT_EQ(run.exit_code, kExitBadArguments) << shown << run.err;
    EXPECT_EQ(run.out, "") << shown;
    EXPECT_THAT(run.err, StartsWith(c.prefix)) << shown;
    ASSERT_FALSE(run.err.empty()) << shown;
    EXPECT_EQ(run.err.find('\n'), run.err.size() - 1) << shown << run.err;
  }
}

// --- Real forecasts ---

// RTOFS into the Strait of Juan de Fuca (land north and south of the route's end): every leg,
// sampled every 120 m between its waypoints, is over water in the file's own mask.
TEST(PlanCommandTest, AnRtofsRouteStaysOnWater) {
  const std::string file = kOceanDir + "wa_RTOFS_global.nc";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "no " << file;
  const PlanRun run = RunPlan({"--forecast", file, "--start", "-125.0,48.0", "--goal",
                               "-124.3,48.3", "--depart", "2024-10-29T00:00:00Z", "--grid-m",
                               test_support::kSanitized ? "4000" : "2000", "--json"});
  ASSERT_EQ(run.exit_code, kExitReached) << run.err;
  const json document = Document(run);
  const json& plan = document["result"]["plan"];
  EXPECT_EQ(plan["forecast_id"], "wa_RTOFS_global");
  // The flat fields say what the proto's nesting says: the last goal's arrival and the travel time.
  const json& last = plan["waypoints"].back();
  google::protobuf::Duration travel;
  ASSERT_TRUE(google::protobuf::util::TimeUtil::FromString(
      plan["travel_time"]["duration"].get<std::string>(), &travel));
  EXPECT_NEAR(
      document["travel_time_s"].get<double>(),
      static_cast<double>(google::protobuf::util::TimeUtil::DurationToNanoseconds(travel)) * 1e-9,
      1e-9);
  google::protobuf::Timestamp depart;
  google::protobuf::Timestamp arrival;
  ASSERT_TRUE(google::protobuf::util::TimeUtil::FromString(plan["depart"]["utc"].get<std::string>(),
                                                           &depart));
  ASSERT_TRUE(google::protobuf::util::TimeUtil::FromString(
      last["arrival"]["utc"].get<std::string>(), &arrival));
  EXPECT_NEAR(document["travel_time_s"].get<double>(),
              static_cast<double>(
                  google::protobuf::util::TimeUtil::DurationToNanoseconds(arrival - depart)) *
                  1e-9,
              1e-3);
  // ETA: the arrival to the nearest second.
  google::protobuf::Timestamp eta;
  ASSERT_TRUE(
      google::protobuf::util::TimeUtil::FromString(document["eta_utc"].get<std::string>(), &eta));
  EXPECT_EQ(eta.nanos(), 0);
  EXPECT_LE(std::abs(static_cast<double>(
                google::protobuf::util::TimeUtil::DurationToNanoseconds(eta - arrival))),
            0.5e9);
  const core::Result<core::ForecastGrid> grid = core::LoadForecast(file);
  ASSERT_TRUE(grid.ok());
  const auto& data = *std::get<std::shared_ptr<const core::ForecastData>>(*grid);
  const auto nearest = [](const std::vector<double>& axis, double x) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < axis.size(); ++i) {
      if (std::abs(axis[i] - x) < std::abs(axis[best] - x)) best = i;
    }
    return best;
  };
  const json& waypoints = plan["waypoints"];
  ASSERT_GE(waypoints.size(), 2U);
  std::size_t samples = 0;
  for (std::size_t n = 0; n + 1 < waypoints.size(); ++n) {
    const double lon0 = waypoints[n]["position"]["geo"]["lon_deg"].get<double>();
    const double lat0 = waypoints[n]["position"]["geo"]["lat_deg"].get<double>();
    const double lon1 = waypoints[n + 1]["position"]["geo"]["lon_deg"].get<double>();
    const double lat1 = waypoints[n + 1]["position"]["geo"]["lat_deg"].get<double>();
    const double km =
        std::hypot((lon1 - lon0) * 111.0 * std::cos(lat0 * M_PI / 180.0), (lat1 - lat0) * 111.0);
    const int steps = std::max(1, static_cast<int>(std::ceil(km / 0.12)));
    for (int s = 0; s <= steps; ++s) {
      const double f = static_cast<double>(s) / steps;
      const double lon = lon0 + (lon1 - lon0) * f;
      const double lat = lat0 + (lat1 - lat0) * f;
      ASSERT_TRUE(data.IsWater(0, nearest(data.lat_deg, lat), nearest(data.lon_deg, lon)))
          << "leg " << n << " crosses land at " << lon << ", " << lat;
      ++samples;
    }
  }
  EXPECT_GT(samples, 500U);
}

// The Arctic at the surface and averaged over a 0-500 m dive band: both reach, at different times.
TEST(PlanCommandTest, ADiveBandChangesTheArcticPlan) {
  const std::string file = kOceanDir + "Arctic20_1to5Feb_2016.nc";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "no " << file;
  const std::vector<std::string> args = {"--forecast", file,       "--start", "4.5,70.5", "--goal",
                                         "3,70",       "--grid-m", "4000",    "--json"};
  const PlanRun surface = RunPlan(args);
  ASSERT_EQ(surface.exit_code, kExitReached) << surface.err;
  std::vector<std::string> dive_args = args;
  dive_args.insert(dive_args.end(), {"--dive-to", "500"});
  const PlanRun dive = RunPlan(dive_args);
  ASSERT_EQ(dive.exit_code, kExitReached) << dive.err;
  EXPECT_NE(Document(surface)["result"]["plan"]["travel_time"],
            Document(dive)["result"]["plan"]["travel_time"]);
}

TEST(PlanCommandTest, ForecastErrorsNameTheFieldOnLandOutsideAndLate) {
  const std::string file = kOceanDir + "wa_RTOFS_global.nc";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "no " << file;
  const auto error = [&](std::vector<std::string> more) {
    std::vector<std::string> args = {"--forecast", file};
    args.insert(args.end(), more.begin(), more.end());
    const PlanRun run = RunPlan(args);
    EXPECT_EQ(run.exit_code, kExitBadArguments);
    return run.err;
  };
  EXPECT_THAT(error({"--start", "-123.5,47.6", "--goal", "-125.5,47.5"}),
              StartsWith("zermelo-plan: start: (-123.5, 47.6) is outside the forecast area"));
  EXPECT_THAT(error({"--start", "-125.5,47.5", "--goal", "-124.8,48.2"}),
              StartsWith("zermelo-plan: goals[0]: (-124.8, 48.2) is on land in wa_RTOFS_global"));
  EXPECT_THAT(error({"--start", "-125.5,47.5", "--goal", "-125.6,47.7", "--depart",
                     "2024-11-06T00:00:00Z"}),
              HasSubstr("2024-11-06T00:00:00Z"));
  EXPECT_THAT(error({"--start", "-125.5,47.5", "--goal", "-125.6,47.7", "--climb-to", "5"}),
              StartsWith("zermelo-plan: --dive-to: needed with --climb-to"));
}

}  // namespace
}  // namespace zermelo::plan
