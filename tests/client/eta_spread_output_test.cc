// The ETA spread's flags (mission_cli/spread_flags.h) and how the CLIs show a spread: the table's
// lines and the JSON's flat fields (client/plan_table.h, client/json_output.h).
#include <optional>
#include <string>
#include <vector>

#include <google/protobuf/util/time_util.h>
#include <gtest/gtest.h>

#include "client/json_output.h"
#include "client/plan_table.h"
#include "mission_cli/mission_flags.h"
#include "mission_cli/usage_error.h"

namespace zermelo::client {
namespace {

namespace v1 = zermelo::v1;
using google::protobuf::util::TimeUtil;
using mission_cli::FieldKind;

v1::MissionRequest Build(std::vector<std::string> args) {
  CLI::App app;
  mission_cli::PlanFlags flags;
  mission_cli::AddPlanFlags(&app, &flags);
  std::vector<std::string> all = {"--forecast",   "wcofs",  "--start",
                                  "-124.5,48.25", "--goal", "-124,48.25"};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<std::string> reversed(all.rbegin(), all.rend());
  app.parse(reversed);
  return mission_cli::BuildMissionRequest(flags, FieldKind::kGridded, std::nullopt);
}

std::string Refusal(std::vector<std::string> args) {
  try {
    (void)Build(std::move(args));
  } catch (const mission_cli::UsageError& error) {
    return error.what();
  }
  return "";
}

TEST(EtaSpreadFlagsTest, FlagsSetTheOptionsAndLeaveTheRestToTheServer) {
  const v1::MissionRequest none = Build({});
  EXPECT_FALSE(none.has_eta_spread());
  const v1::MissionRequest plain = Build({"--eta-spread", "100"});
  EXPECT_EQ(plain.eta_spread().members(), 100);
  EXPECT_FALSE(plain.eta_spread().has_seed());
  EXPECT_FALSE(plain.eta_spread().has_speed_error());  // the server's default
  const v1::MissionRequest full =
      Build({"--eta-spread", "20", "--spread-seed", "12", "--spread-speed-error", "0",
             "--spread-speed-dist", "uniform", "--spread-time-offset-sd", "90min",
             "--spread-perturbation-mps", "0.1", "--spread-length-m", "5000"});
  const v1::EtaSpreadOptions& o = full.eta_spread();
  EXPECT_EQ(o.seed().value(), 12U);
  EXPECT_TRUE(o.has_speed_error());
  EXPECT_EQ(o.speed_error().value(), 0.0);
  EXPECT_EQ(o.speed_distribution(), v1::SPEED_ERROR_DISTRIBUTION_UNIFORM);
  EXPECT_EQ(o.time_offset_sd_s().value(), 5400.0);
  EXPECT_EQ(o.perturbation_mps().value(), 0.1);
  EXPECT_EQ(o.perturbation_length_m().value(), 5000.0);
}

TEST(EtaSpreadFlagsTest, BadValuesNameTheFlag) {
  EXPECT_EQ(Refusal({"--spread-seed", "3"}), "--spread-seed: needs --eta-spread N");
  EXPECT_EQ(Refusal({"--eta-spread", "5", "--spread-speed-dist", "cauchy"}),
            "--spread-speed-dist: 'cauchy' is not one of normal, uniform");
  EXPECT_EQ(Refusal({"--eta-spread", "5", "--spread-seed", "1.5"}),
            "--spread-seed: '1.5' is not a whole number >= 0");
  EXPECT_NE(
      Refusal({"--eta-spread", "5", "--spread-speed-error", "-0.1"}).find("--spread-speed-error: "),
      std::string::npos);
  EXPECT_NE(Refusal({"--eta-spread", "5", "--spread-time-offset-sd", "soon"})
                .find("--spread-time-offset-sd: 'soon' is not a duration"),
            std::string::npos);
}

v1::Time Utc(std::int64_t seconds) {
  v1::Time t;
  *t.mutable_utc() = TimeUtil::SecondsToTimestamp(seconds);
  return t;
}

v1::TimeSpan Span(std::int64_t seconds) {
  v1::TimeSpan s;
  *s.mutable_duration() = TimeUtil::SecondsToDuration(seconds);
  return s;
}

v1::PlanResult WithSpread() {
  v1::PlanResult result;
  result.set_outcome(v1::OUTCOME_REACHED);
  v1::Plan* plan = result.mutable_plan();
  *plan->mutable_depart() = Utc(1730160000);
  *plan->mutable_arrival() = Utc(1730160000 + 36000);
  *plan->mutable_travel_time() = Span(36000);
  v1::EtaSpread* s = result.mutable_eta_spread();
  s->set_members(100);
  s->set_finished(100);
  s->set_cannot_fly(3);
  s->set_cannot_fly_fraction(0.03);
  s->set_seed(1);
  *s->mutable_arrival_p10() = Utc(1730160000 + 33000);
  *s->mutable_arrival_p50() = Utc(1730160000 + 36100);
  *s->mutable_travel_p10() = Span(33000);
  *s->mutable_travel_p50() = Span(36100);
  // P90 absent: the route is not flown that often.
  return result;
}

TEST(EtaSpreadOutputTest, TheTableShowsQuantilesAndWhatCannotFly) {
  const std::string text = FormatPlanResult(WithSpread());
  EXPECT_NE(text.find("ETA spread (100 members, seed 1): P10 2024-10-29T09:10:00Z  P50 "
                      "2024-10-29T10:01:40Z  P90 -"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("3 of 100 members cannot fly the route (3%)"), std::string::npos) << text;
  v1::PlanResult stopped = WithSpread();
  stopped.mutable_eta_spread()->set_finished(40);
  stopped.mutable_eta_spread()->set_termination(v1::TERMINATION_DEADLINE);
  EXPECT_NE(FormatPlanResult(stopped).find("stopped (deadline) after 40 of 100 members"),
            std::string::npos);
}

TEST(EtaSpreadOutputTest, JsonHasFlatFieldsBesideTheProtoMapping) {
  const v1::PlanResult result = WithSpread();
  const nlohmann::json doc = PlanJson(result, result, {});
  EXPECT_EQ(doc["eta_p10_utc"], "2024-10-29T09:10:00Z");
  EXPECT_EQ(doc["eta_p50_utc"], "2024-10-29T10:01:40Z");
  EXPECT_TRUE(doc["eta_p90_utc"].is_null());
  EXPECT_EQ(doc["travel_p10_s"], 33000.0);
  EXPECT_TRUE(doc["travel_p90_s"].is_null());
  EXPECT_EQ(doc["eta_spread_members"], 100);
  EXPECT_EQ(doc["eta_spread_cannot_fly_fraction"], 0.03);
  EXPECT_EQ(doc["result"]["eta_spread"]["cannot_fly"], 3);
  v1::PlanResult plain = result;
  plain.clear_eta_spread();
  const nlohmann::json none = PlanJson(plain, plain, {});
  EXPECT_TRUE(none.contains("eta_p50_utc"));
  EXPECT_TRUE(none["eta_p50_utc"].is_null());
}

}  // namespace
}  // namespace zermelo::client
