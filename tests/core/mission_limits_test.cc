// Mission options that double precision or a glider cannot honour are refused up front, naming
// the field (issue 14).
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "core/cost/edge_cost.h"
#include "core/field/analytic_fields.h"
#include "core/mission/mission.h"
#include "tests/support/jet_cases.h"

namespace zermelo::core {
namespace {

MissionRequest Jet() {
  MissionRequest request;
  request.source = AnalyticSource{"jet", std::make_shared<MeanderingJet>(), nullptr};
  request.start = test_support::kJetP1.start;
  request.goals = {test_support::kJetP1.goal};
  request.depart_time = 0.0;
  request.speed = 0.5;
  request.grid_spacing = 0.4;
  return request;
}

void ExpectRefused(const MissionRequest& request, const std::string& message) {
  const Result<MissionResult> result = PlanMission(request);
  ASSERT_FALSE(result.ok()) << message;
  EXPECT_EQ(result.status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(result.status().message().rfind(message, 0), 0U) << result.status().message();
}

TEST(MissionLimitsTest, ToleranceBelowWhatADoubleResolvesIsRefused) {
  MissionRequest request = Jet();
  request.tolerance = 1e-300;
  ExpectRefused(request, "tolerance: must be within [1e-12, 0.1)");
  request.tolerance = 0.5;
  ExpectRefused(request, "tolerance");
}

TEST(MissionLimitsTest, AnalyticTimesAreBoundedWherePrecisionHolds) {
  MissionRequest request = Jet();
  request.depart_time = 1e16;
  ExpectRefused(request, "depart_time: must be within +-1e+06");
  request.depart_time.reset();
  request.departure_window = DepartureWindow{0.0, 1e16, 1.0, 0.0, 0.0};
  ExpectRefused(request, "departure_window.end");
}

TEST(MissionLimitsTest, AGoalWhereTheGliderAlreadyIsIsRefusedNamingIt) {
  MissionRequest request = Jet();
  request.goals = {request.start};
  ExpectRefused(request, "goals[0]: the same point as the start");
  request.goals = {{8.8, 2.0}, {8.8, 2.0}};
  ExpectRefused(request, "goals[1]: the same point as goals[0]");
}

// Far from time 0 a double resolves ~ulp(t): an edge at Unix times with the tightest tolerance
// meets it within the rounding of t instead of halving to the shortest segment (2^-24 of the
// edge) on every step, which took millions of current samples per edge.
TEST(EdgeCostPrecisionTest, TightToleranceAtUnixTimesEndsAtTheRoundingOfTime) {
  const MeanderingJet jet;
  FieldProbe probe(jet);
  EdgeCost cost({.speed = 0.5, .relative_tolerance = kMinRelativeTolerance}, probe);
  const std::optional<double> time = cost.TravelTime({1.2, -2.0}, {1.6, -2.0}, 1.7e9);
  ASSERT_TRUE(time.has_value());
  EXPECT_GT(*time, 0.0);
  EXPECT_LT(probe.calls(), 10000U);
}

}  // namespace
}  // namespace zermelo::core
