// Missions stopped at a chosen point, for the tests of approximate outcomes: the stop is injected
// from the progress callback (a stop token requested, or the deadline set in the past) at the
// first report of a stage, never timed by the clock, so the stage it cuts short is always the same.
#pragma once

#include <cstddef>
#include <memory>
#include <stop_token>
#include <vector>

#include <gtest/gtest.h>

#include "core/field/analytic_fields.h"
#include "core/mission/mission.h"
#include "core/route/leg_flight.h"
#include "tests/support/jet_cases.h"

namespace zermelo::test_support {

// P1 of DESIGN.md over the meandering jet, smoothed and refined.
inline core::MissionRequest JetP1Mission() {
  core::MissionRequest request;
  request.source = core::AnalyticSource{"jet", std::make_shared<core::MeanderingJet>(), nullptr};
  request.start = kJetP1.start;
  request.goals = {kJetP1.goal};
  request.depart_time = 0.0;
  request.speed = 0.5;
  request.grid_spacing = 0.4;
  request.smooth = true;
  request.refine = true;
  return request;
}

enum class StopKind { kCancel, kDeadline };

// Plans `request` on the calling thread and stops it at the first progress report of `stage`;
// for kDeparture, at the report of the `after`-th departure evaluation.
inline core::Result<core::MissionResult> PlanStopped(const core::MissionRequest& request,
                                                     core::MissionStage stage, StopKind kind,
                                                     int after = 1) {
  std::stop_source source;
  // PlanMission polls this very object (it takes it by reference), so a deadline set in the past
  // from the callback fires at the next poll, as a real deadline passing there would. The
  // callback runs on this thread (no pool), so no other thread reads it meanwhile.
  core::StopCondition stop(source.get_token());
  int departures = 0;
  const core::MissionProgressCallback progress = [&](const core::MissionProgress& p) {
    if (p.stage != stage) return;
    if (stage == core::MissionStage::kDeparture && (!p.departure || ++departures < after)) return;
    if (kind == StopKind::kCancel) {
      source.request_stop();
    } else {
      stop = core::StopCondition::WithDeadline(core::StopCondition::Clock::time_point::min());
    }
  };
  return core::PlanMission(request, nullptr, progress, stop);
}

// The plan is a route the glider can fly: re-flown from its departure, every waypoint is reached
// at the time the plan says, and it ends at the last goal.
inline void ExpectFlownToTheGoal(const core::MissionResult& result,
                                 const core::MissionRequest& request) {
  ASSERT_TRUE(result.world);
  const core::Plan& plan = result.plan;
  ASSERT_GE(plan.waypoints.size(), 2U);
  std::vector<core::Vec2> points;
  points.reserve(plan.waypoints.size());
  for (const core::PlanWaypoint& w : plan.waypoints) points.push_back(w.local);
  core::FlightContext context;
  context.field = result.world->field.get();
  context.obstacles = result.world->obstacles.get();
  context.cost.speed = request.speed;
  context.cost.relative_tolerance = request.tolerance;
  context.depth_m = result.world->depth_m;
  const std::optional<std::vector<double>> times =
      core::FlyPolyline(points, plan.depart_time, context);
  ASSERT_TRUE(times.has_value()) << "the plan cannot be flown";
  for (std::size_t k = 0; k < points.size(); ++k) {
    EXPECT_NEAR((*times)[k], plan.waypoints[k].time, 1e-9 * (1.0 + std::abs((*times)[k])))
        << "waypoint " << k;
  }
  EXPECT_NEAR(plan.arrival_time(), times->back(), 1e-9 * (1.0 + std::abs(times->back())));
  EXPECT_TRUE(plan.waypoints.back().is_goal);
  EXPECT_EQ(plan.waypoints.back().lon_lat.lon_deg, request.goals.back().x());
  EXPECT_EQ(plan.waypoints.back().lon_lat.lat_deg, request.goals.back().y());
  EXPECT_NEAR((points.back() - request.goals.back()).norm(), 0.0, 1e-9);
}

}  // namespace zermelo::test_support
