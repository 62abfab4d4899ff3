// The ETA spread end to end on a real forecast (wa_RTOFS_global.nc): zermelo-plan's engine and the
// in-process server give the same spread for the same seed (the server's pool has 2 threads,
// zermelo-plan's the container's CPUs); with no error every member arrives with the plan; a
// speed error alone brackets the plan's arrival between P10 and P90 and a larger one widens the
// spread; bad options are refused naming the field, in the server's words.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "plan/local_planner.h"
#include "tests/server/service_fixture.h"
#include "tests/support/rtofs_mission.h"

namespace zermelo::plan {
namespace {

namespace v1 = zermelo::v1;
using server::test::InProcessServer;

double Seconds(const v1::Time& t) {
  return static_cast<double>(t.utc().seconds()) + 1e-9 * t.utc().nanos();
}

// The RTOFS mission of local_planner_test (Juan de Fuca approaches), with a spread.
v1::MissionRequest RtofsMission(int members) {
  v1::MissionRequest mission = test_support::RtofsStraitMission();
  mission.set_grid_spacing_m(4000);
  mission.mutable_eta_spread()->set_members(members);
  mission.mutable_eta_spread()->mutable_seed()->set_value(7);
  return mission;
}

// Only a speed error of `fraction` (normal): every other error of the model off.
void SpeedOnly(v1::MissionRequest& mission, double fraction) {
  v1::EtaSpreadOptions* o = mission.mutable_eta_spread();
  o->mutable_speed_error()->set_value(fraction);
  o->mutable_current_scale_sd()->set_value(0.0);
  o->mutable_rotation_sd_deg()->set_value(0.0);
  o->mutable_time_offset_sd_s()->set_value(0.0);
  o->mutable_perturbation_mps()->set_value(0.0);
}

core::Result<v1::PlanResult> PlanFile(const v1::MissionRequest& mission) {
  const core::Result<LocalForecast> file =
      OpenLocalForecast(server::test::kOceanDir + "/wa_RTOFS_global.nc", "--forecast");
  if (!file.ok()) return file.status();
  return PlanLocally(mission, *file, nullptr, {});
}

TEST(EtaSpreadLocalTest, TheServerAndZermeloPlanGiveTheSameSpread) {
  if (!server::test::HaveOceanData()) GTEST_SKIP() << "no shared ocean data";
  const v1::MissionRequest mission = RtofsMission(60);  // the default error model
  InProcessServer server;
  const server::test::PlanStream remote = server::test::Plan(server.stub(), mission);
  ASSERT_TRUE(remote.status.ok()) << remote.status.error_message();
  ASSERT_NE(remote.result(), nullptr);
  const core::Result<v1::PlanResult> local = PlanFile(mission);
  ASSERT_TRUE(local.ok()) << local.status().ToString();
  ASSERT_TRUE(local->has_eta_spread());
  const v1::EtaSpread& spread = local->eta_spread();
  EXPECT_EQ(spread.SerializeAsString(), remote.result()->eta_spread().SerializeAsString());
  EXPECT_EQ(spread.members(), 60);
  EXPECT_EQ(spread.finished(), 60);
  EXPECT_EQ(spread.seed(), 7U);
  EXPECT_EQ(spread.termination(), v1::TERMINATION_COMPLETED);
  EXPECT_EQ(spread.plan_arrival().SerializeAsString(), local->plan().arrival().SerializeAsString());
  EXPECT_NEAR(spread.cannot_fly_fraction(), spread.cannot_fly() / 60.0, 1e-12);
  ASSERT_TRUE(spread.has_arrival_p10());
  ASSERT_TRUE(spread.has_arrival_min() && spread.has_arrival_max());
  EXPECT_LE(Seconds(spread.arrival_min()), Seconds(spread.arrival_p10()));
  EXPECT_LE(Seconds(spread.arrival_p10()), Seconds(spread.arrival_max()));
}

TEST(EtaSpreadLocalTest, NoErrorArrivesWithThePlanAndSpeedErrorsSpreadAroundIt) {
  if (!server::test::HaveOceanData()) GTEST_SKIP() << "no shared ocean data";
  v1::MissionRequest mission = RtofsMission(40);
  SpeedOnly(mission, 0.0);
  const core::Result<v1::PlanResult> zero = PlanFile(mission);
  ASSERT_TRUE(zero.ok()) << zero.status().ToString();
  ASSERT_EQ(zero->outcome(), v1::OUTCOME_REACHED);
  const double plan = Seconds(zero->plan().arrival());
  const double travel = plan - Seconds(zero->plan().waypoints(0).arrival());
  const v1::EtaSpread& none = zero->eta_spread();
  EXPECT_EQ(none.cannot_fly(), 0);
  for (const v1::Time* t : {&none.arrival_p10(), &none.arrival_p50(), &none.arrival_p90(),
                            &none.arrival_min(), &none.arrival_max()}) {
    EXPECT_NEAR(Seconds(*t), plan, 1e-6 * travel);
  }
  double previous = 0.0;
  for (const double fraction : {0.02, 0.05}) {
    SpeedOnly(mission, fraction);
    const core::Result<v1::PlanResult> spread = PlanFile(mission);
    ASSERT_TRUE(spread.ok()) << spread.status().ToString();
    const v1::EtaSpread& s = spread->eta_spread();
    ASSERT_TRUE(s.has_arrival_p10() && s.has_arrival_p90()) << fraction;
    // Faster gliders arrive earlier: the plan's own speed is the median member's.
    EXPECT_LT(Seconds(s.arrival_p10()), plan);
    EXPECT_GT(Seconds(s.arrival_p90()), plan);
    const double width = Seconds(s.arrival_p90()) - Seconds(s.arrival_p10());
    EXPECT_GT(width, previous) << fraction;
    previous = width;
  }
}

TEST(EtaSpreadLocalTest, BadOptionsAreRefusedNamingTheField) {
  const auto refusal = [](const v1::MissionRequest& mission) {
    InProcessServer server;
    const server::test::PlanStream remote = server::test::Plan(server.stub(), mission);
    EXPECT_EQ(remote.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
    return remote.status.error_message();
  };
  v1::MissionRequest mission = server::test::JetP1();
  mission.mutable_eta_spread()->set_members(-1);
  EXPECT_EQ(refusal(mission), "eta_spread.members: must be >= 0 (got -1)");
  mission.mutable_eta_spread()->set_members(1001);
  EXPECT_EQ(refusal(mission), "eta_spread.members: at most 1000 (got 1001)");
  mission.mutable_eta_spread()->set_members(10);
  mission.mutable_eta_spread()->mutable_speed_error()->set_value(-0.1);
  EXPECT_EQ(refusal(mission), "eta_spread.speed_error: must be finite and >= 0 (got -0.1)");
  mission.mutable_eta_spread()->clear_speed_error();
  mission.mutable_eta_spread()->mutable_rotation_sd_deg()->set_value(std::nan(""));
  EXPECT_EQ(refusal(mission).rfind("eta_spread.rotation_sd_deg: must be finite", 0), 0U);
  mission.mutable_eta_spread()->clear_rotation_sd_deg();
  mission.mutable_eta_spread()->mutable_perturbation_length_m()->set_value(0.0);
  EXPECT_EQ(refusal(mission).rfind("eta_spread.perturbation_length_m: must be positive", 0), 0U);
  // zermelo-plan refuses in the same words.
  const core::Result<LocalForecast> jet = OpenLocalForecast("jet", "--forecast");
  ASSERT_TRUE(jet.ok());
  const core::Result<v1::PlanResult> local = PlanLocally(mission, *jet, nullptr, {});
  ASSERT_FALSE(local.ok());
  EXPECT_EQ(local.status().message().rfind("eta_spread.perturbation_length_m:", 0), 0U);
}

}  // namespace
}  // namespace zermelo::plan
