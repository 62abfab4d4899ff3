// Outcomes as data: a stop during smoothing, refinement or a departure search keeps the route
// found until then (kApproximate, with the termination and the stage), re-flown to the goal; a
// stop before any route exists is CANCELLED / DEADLINE_EXCEEDED. Every stop is injected from the
// progress callback (tests/support/stopped_mission.h), never timed.
#include <limits>
#include <stop_token>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/mission/mission.h"
#include "tests/support/jet_cases.h"
#include "tests/support/stopped_mission.h"

namespace zermelo::core {
namespace {

using test_support::ExpectFlownToTheGoal;
using test_support::JetP1Mission;
using test_support::PlanStopped;
using test_support::StopKind;
using ::testing::HasSubstr;

MissionResult Complete(const MissionRequest& request) {
  Result<MissionResult> result = PlanMission(request);
  EXPECT_TRUE(result.ok()) << result.status().ToString();
  return result.ok() ? std::move(result).value() : MissionResult{};
}

// The deadline fires as the refinement starts: the smoothed route, re-flown, slower than the
// refined plan the full pipeline finds and no faster than the optimum T*.
TEST(MissionOutcomeTest, ADeadlineDuringRefinementKeepsTheSmoothedRoute) {
  const MissionRequest request = JetP1Mission();
  const MissionResult full = Complete(request);
  ASSERT_EQ(full.outcome, MissionOutcome::kReached);
  EXPECT_EQ(full.plan.stats.termination, Termination::kCompleted);

  const Result<MissionResult> stopped =
      PlanStopped(request, MissionStage::kRefining, StopKind::kDeadline);
  ASSERT_TRUE(stopped.ok()) << stopped.status().ToString();
  EXPECT_EQ(stopped->outcome, MissionOutcome::kApproximate);
  EXPECT_EQ(stopped->plan.stats.termination, Termination::kDeadline);
  EXPECT_EQ(stopped->plan.stats.termination_stage, MissionStage::kRefining);
  EXPECT_THAT(stopped->reason, HasSubstr("deadline exceeded during refining"));
  ExpectFlownToTheGoal(*stopped, request);
  // The refinement stopped before its first step: the smoothed route, as smoothing left it.
  const PlanStats& stats = stopped->plan.stats;
  EXPECT_NEAR(stopped->plan.travel_time, full.plan.stats.smoothed_travel_time, 1e-9);
  EXPECT_EQ(stopped->plan.waypoints.size(), full.plan.stats.smoothed_waypoints);
  EXPECT_EQ(stats.smoothed_travel_time, full.plan.stats.smoothed_travel_time);
  EXPECT_GT(stopped->plan.travel_time, full.plan.travel_time);
  EXPECT_GE(stopped->plan.travel_time, test_support::kJetP1.t_star * (1.0 - 1e-9));
  EXPECT_FALSE(stats.optimal_control_travel_time.has_value());
}

// A cancellation as smoothing starts: the graph route, re-flown.
TEST(MissionOutcomeTest, ACancelDuringSmoothingKeepsTheGraphRoute) {
  const MissionRequest request = JetP1Mission();
  const Result<MissionResult> stopped =
      PlanStopped(request, MissionStage::kSmoothing, StopKind::kCancel);
  ASSERT_TRUE(stopped.ok()) << stopped.status().ToString();
  EXPECT_EQ(stopped->outcome, MissionOutcome::kApproximate);
  EXPECT_EQ(stopped->plan.stats.termination, Termination::kCancelled);
  EXPECT_EQ(stopped->plan.stats.termination_stage, MissionStage::kSmoothing);
  ExpectFlownToTheGoal(*stopped, request);
  const PlanStats& stats = stopped->plan.stats;
  EXPECT_EQ(stopped->plan.waypoints.size(), stats.graph_waypoints);
  // The graph's own times and the re-flight's agree to the edges' integration tolerance.
  EXPECT_NEAR(stopped->plan.travel_time, stats.graph_travel_time,
              10 * request.tolerance * stats.graph_travel_time);
  EXPECT_EQ(stats.refined_waypoints, 0U);  // refinement never started
  EXPECT_TRUE(stats.refinement_control.empty());
}

// Stopped in the graph search there is no route: a status, not an outcome.
TEST(MissionOutcomeTest, AStopDuringTheSearchIsAStatus) {
  const MissionRequest request = JetP1Mission();
  const Result<MissionResult> cancelled =
      PlanStopped(request, MissionStage::kSearching, StopKind::kCancel);
  ASSERT_FALSE(cancelled.ok());
  EXPECT_EQ(cancelled.status().code(), StatusCode::kCancelled);
  EXPECT_THAT(cancelled.status().message(), HasSubstr("during the search of leg 1 of 1"));
  const Result<MissionResult> late =
      PlanStopped(request, MissionStage::kSearching, StopKind::kDeadline);
  ASSERT_FALSE(late.ok());
  EXPECT_EQ(late.status().code(), StatusCode::kDeadlineExceeded);
}

// A stop in the smoothing of a leg before the last leaves no route to the last goal.
TEST(MissionOutcomeTest, AStopBeforeTheLastLegIsAStatus) {
  MissionRequest request = JetP1Mission();
  request.goals = {{5.2, 0.0}, test_support::kJetP1.goal};
  const Result<MissionResult> stopped =
      PlanStopped(request, MissionStage::kSmoothing, StopKind::kCancel);
  ASSERT_FALSE(stopped.ok());
  EXPECT_EQ(stopped.status().code(), StatusCode::kCancelled);
  EXPECT_THAT(stopped.status().message(),
              HasSubstr("smoothing of leg 1 of 2, before the later legs were searched"));
}

// A departure sweep stopped after k of its samples: the best of those k, planned along its own
// evaluated graph route (re-flown), the k samples, and no curve.
TEST(MissionOutcomeTest, ADepartureSweepStoppedAfterKSamplesKeepsTheBestOfThem) {
  MissionRequest request = JetP1Mission();
  request.depart_time.reset();
  request.grid_spacing = 0.8;
  request.departure_window = DepartureWindow{0.0, 6.0, 0.75, 0.05, 0.0};
  constexpr int kDone = 4;
  const Result<MissionResult> stopped =
      PlanStopped(request, MissionStage::kDeparture, StopKind::kCancel, kDone);
  ASSERT_TRUE(stopped.ok()) << stopped.status().ToString();
  EXPECT_EQ(stopped->outcome, MissionOutcome::kApproximate);
  EXPECT_EQ(stopped->plan.stats.termination, Termination::kCancelled);
  EXPECT_EQ(stopped->plan.stats.termination_stage, MissionStage::kDeparture);
  ASSERT_TRUE(stopped->departure.has_value());
  const DepartureResult& d = *stopped->departure;
  EXPECT_EQ(d.termination, Termination::kCancelled);
  EXPECT_EQ(d.termination_stage, DepartureStage::kSampling);
  ASSERT_EQ(d.samples.size(), static_cast<std::size_t>(kDone));
  EXPECT_EQ(d.samples_planned, 9);
  EXPECT_TRUE(d.interpolant.empty());
  double best = std::numeric_limits<double>::infinity();
  double best_depart = 0.0;
  for (const DepartureSample& s : d.samples) {
    ASSERT_TRUE(s.travel_time.has_value());
    if (*s.travel_time < best) {
      best = *s.travel_time;
      best_depart = s.depart_time;
    }
  }
  EXPECT_EQ(d.best_travel_time, best);
  EXPECT_EQ(d.best_depart_time, best_depart);
  EXPECT_EQ(stopped->plan.depart_time, best_depart);
  ExpectFlownToTheGoal(*stopped, request);
  EXPECT_NEAR(stopped->plan.travel_time, best, 10 * request.tolerance * best);

  // The same departure planned without a stop: the kept route is that graph route.
  MissionRequest at_best = request;
  at_best.departure_window.reset();
  at_best.depart_time = best_depart;
  at_best.smooth = false;
  at_best.refine = false;
  const MissionResult graph = Complete(at_best);
  ASSERT_EQ(graph.outcome, MissionOutcome::kReached);
  EXPECT_EQ(stopped->plan.waypoints.size(), graph.plan.waypoints.size());
  EXPECT_NEAR(stopped->plan.travel_time, graph.plan.travel_time,
              10 * request.tolerance * graph.plan.travel_time);
}

// The refinement's iteration cap is no stop: the plan is reached, and says the cap was hit.
TEST(MissionOutcomeTest, TheIterationCapIsATerminationNotAnApproximation) {
  MissionRequest request = JetP1Mission();
  request.refinement.max_iterations = 1;
  request.refinement.optimal_control = false;
  const MissionResult capped = Complete(request);
  EXPECT_EQ(capped.outcome, MissionOutcome::kReached);
  EXPECT_EQ(capped.plan.stats.termination, Termination::kIterationCap);
  EXPECT_EQ(capped.plan.stats.termination_stage, MissionStage::kRefining);
}

TEST(MissionOutcomeTest, NamesAreOneTable) {
  EXPECT_EQ(MissionOutcomeName(MissionOutcome::kReached), "reached");
  EXPECT_EQ(MissionOutcomeName(MissionOutcome::kApproximate), "approximate");
  EXPECT_EQ(MissionOutcomeName(MissionOutcome::kUnreachable), "unreachable");
  EXPECT_EQ(TerminationName(Termination::kIterationCap), "iteration-cap");
  EXPECT_TRUE(IsStop(Termination::kDeadline));
  EXPECT_TRUE(IsStop(Termination::kCancelled));
  EXPECT_FALSE(IsStop(Termination::kIterationCap));
  EXPECT_FALSE(IsStop(Termination::kCompleted));
}

}  // namespace
}  // namespace zermelo::core
