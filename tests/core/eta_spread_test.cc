// The ETA spread (core/spread/): with no error every member is the plan; closed forms for a
// straight leg in uniform flow (speed error, current scale and rotation) member by member and in
// the quantiles; the spread grows with the perturbation; the result depends on the seed alone,
// not on the threads; members that cannot fly; a stop; the random field's covariance; bad options.
#include "core/spread/eta_spread.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <random>
#include <stop_token>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/field/analytic_fields.h"
#include "core/mission/mission.h"
#include "core/mission/mission_map.h"
#include "core/mission/mission_spread.h"
#include "core/spread/arrival_summary.h"
#include "core/spread/member_errors.h"
#include "core/spread/random_modes.h"
#include "tests/support/jet_cases.h"

namespace zermelo::core {
namespace {

using ::testing::HasSubstr;

// No error at all: every member flies the forecast at the plan's speed.
EtaErrorModel ZeroModel() {
  EtaErrorModel m;
  m.speed_error = 0.0;
  m.current_scale_sd = 0.0;
  m.rotation_sd_deg = 0.0;
  m.time_offset_sd_s = 0.0;
  m.perturbation_mps = 0.0;
  return m;
}

// A straight leg of d = 80 km east through a uniform current, at 0.3 m/s.
struct StraightLeg {
  explicit StraightLeg(Vec2 current)
      : field(std::move(current), Box{Vec2(0.0, 0.0), Vec2(100000.0, 100000.0)}) {
    context.field = &field;
    context.cost.speed = kSpeed;
  }
  double Plan() const { return kDistance / (kSpeed + field.Velocity(route[0], 0.0, 0.0).x()); }
  Result<EtaSpread> Fly(const EtaSpreadOptions& options, ThreadPool* pool = nullptr) const {
    return FlyEtaSpread(route, 0.0, Plan(), context, options, pool);
  }

  static constexpr double kDistance = 80000.0;
  static constexpr double kSpeed = 0.3;
  UniformCurrent field;
  std::vector<Vec2> route{Vec2(10000.0, 50000.0), Vec2(90000.0, 50000.0)};
  FlightContext context;
};

TEST(EtaSpreadTest, ZeroErrorMembersArriveWithThePlan) {
  // The jet's P1 mission, smoothed: a multi-waypoint route through a time-varying field.
  MissionRequest request;
  request.source = AnalyticSource{"jet", std::make_shared<MeanderingJet>(), nullptr};
  request.start = test_support::kJetP1.start;
  request.goals = {test_support::kJetP1.goal};
  request.depart_time = 0.0;
  request.speed = 0.5;
  request.grid_spacing = 0.4;
  EtaSpreadOptions options;
  options.members = 16;
  options.model = ZeroModel();
  request.eta_spread = options;
  Result<MissionResult> result = PlanMission(request);
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  ASSERT_GT(result->plan.waypoints.size(), 2U);
  ASSERT_TRUE(AddEtaSpread(request, *result, nullptr, {}).ok());
  ASSERT_TRUE(result->eta_spread);
  const EtaSpread& spread = *result->eta_spread;
  EXPECT_EQ(spread.finished, 16);
  EXPECT_EQ(spread.arrival.failed, 0);
  const double plan = result->plan.arrival_time();
  for (const double t : spread.member_arrivals) {
    EXPECT_NEAR(t, plan, 1e-9 * result->plan.travel_time);
  }
  ASSERT_TRUE(spread.arrival.p10 && spread.arrival.p90);
  EXPECT_NEAR(*spread.arrival.p10, plan, 1e-9 * result->plan.travel_time);
  EXPECT_NEAR(*spread.arrival.p90, plan, 1e-9 * result->plan.travel_time);
  EXPECT_DOUBLE_EQ(spread.plan_arrival, plan);
}

// A forecast late by dt: the member leaving at t0 sees the forecast's ocean of t0 + dt all the
// way, so it flies exactly as the plan's route would leaving at t0 + dt through the forecast.
TEST(EtaSpreadTest, ATimeOffsetIsTheRouteFlownLater) {
  MissionRequest request;
  request.source = AnalyticSource{"jet", std::make_shared<MeanderingJet>(), nullptr};
  request.start = test_support::kJetP1.start;
  request.goals = {test_support::kJetP1.goal};
  request.depart_time = 0.0;
  request.speed = 0.5;
  request.grid_spacing = 0.4;
  const Result<MissionResult> planned = PlanMission(request);
  ASSERT_TRUE(planned.ok()) << planned.status().ToString();
  std::vector<Vec2> route;
  for (const PlanWaypoint& w : planned->plan.waypoints) route.push_back(w.local);
  FlightContext context;
  context.field = planned->world->field.get();
  context.cost.speed = request.speed;
  const double plan = planned->plan.arrival_time();
  int compared = 0;
  for (const double dt : {0.05, 0.1, 0.2}) {
    const std::optional<std::vector<double>> later = FlyPolyline(route, dt, context);
    if (!later) continue;
    EXPECT_GT(std::abs((later->back() - dt) - plan), 1e-4) << dt;  // the jet moves: not vacuous
    EtaSpreadOptions options;
    options.members = 2;
    options.model = ZeroModel();
    options.model.time_offset_s = dt;
    const Result<EtaSpread> spread = FlyEtaSpread(route, 0.0, plan, context, options, nullptr);
    ASSERT_TRUE(spread.ok()) << spread.status().ToString();
    for (const double t : spread->member_arrivals) EXPECT_NEAR(t, later->back() - dt, 1e-7 * plan);
    ++compared;
  }
  EXPECT_GT(compared, 0);
}

// The map notes the spread in its legend, below the ETA, and says nothing without one.
TEST(EtaSpreadTest, TheMapShowsTheSpreadInItsLegend) {
  MissionRequest request;
  request.source = AnalyticSource{"jet", std::make_shared<MeanderingJet>(), nullptr};
  request.start = test_support::kJetP1.start;
  request.goals = {test_support::kJetP1.goal};
  request.depart_time = 0.0;
  request.speed = 0.5;
  request.grid_spacing = 0.4;
  Result<MissionResult> result = PlanMission(request);
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  const Result<std::string> plain = RenderMissionMap(*result);
  ASSERT_TRUE(plain.ok());
  EXPECT_EQ(plain->find("eta-spread"), std::string::npos);
  EtaSpreadOptions options;
  options.members = 20;
  options.model = ZeroModel();
  options.model.speed_error = 0.05;
  request.eta_spread = options;
  ASSERT_TRUE(AddEtaSpread(request, *result, nullptr, {}).ok());
  const Result<std::string> map = RenderMissionMap(*result);
  ASSERT_TRUE(map.ok()) << map.status().ToString();
  EXPECT_THAT(*map, HasSubstr("<g id=\"eta-spread\">"));
  EXPECT_THAT(*map, HasSubstr("ETA spread of 20 members: P10 "));
  EXPECT_THAT(*map, HasSubstr("0% cannot fly"));
}

TEST(EtaSpreadTest, UnreachablePlanGetsNoSpread) {
  MissionResult result;
  result.outcome = MissionOutcome::kUnreachable;
  MissionRequest request;
  request.eta_spread = EtaSpreadOptions{};
  ASSERT_TRUE(AddEtaSpread(request, result, nullptr, {}).ok());
  EXPECT_FALSE(result.eta_spread);
}

// Still water, speed error only: each member's T = d / (V (1 + e)) for its own e, and the
// quantiles follow e's: T is decreasing in e, so T's P10 is at e's P90.
TEST(EtaSpreadTest, SpeedErrorInStillWaterHasTheClosedForm) {
  const StraightLeg leg(Vec2::Zero());
  for (const SpeedErrorDistribution dist :
       {SpeedErrorDistribution::kUniform, SpeedErrorDistribution::kNormal}) {
    EtaSpreadOptions options;
    options.members = 4000;
    options.seed = 11;
    options.model = ZeroModel();
    options.model.speed_distribution = dist;
    const double f = dist == SpeedErrorDistribution::kUniform ? 0.2 : 0.05;
    options.model.speed_error = f;
    const Result<EtaSpread> spread = leg.Fly(options);
    ASSERT_TRUE(spread.ok()) << spread.status().ToString();
    for (int i = 0; i < options.members; ++i) {
      const double factor = DrawMemberErrors(options.model, options.seed, i).speed_factor;
      EXPECT_NEAR(spread->member_arrivals[static_cast<std::size_t>(i)],
                  StraightLeg::kDistance / (StraightLeg::kSpeed * factor),
                  1e-7 * StraightLeg::kDistance / 0.3);
    }
    // e's quantiles at 0.1, 0.5 and 0.9, and the standard error of an empirical p-quantile,
    // sqrt(p (1 - p) / N) / pdf(e_p).
    const double z90 = 1.2815515655446004;  // the standard normal's 0.9 quantile
    const bool uniform = dist == SpeedErrorDistribution::kUniform;
    const double e90 = uniform ? 0.8 * f : z90 * f;
    const double pdf90 = uniform
                             ? 1.0 / (2.0 * f)
                             : std::exp(-0.5 * z90 * z90) / (f * std::sqrt(2.0 * std::numbers::pi));
    const double pdf50 = uniform ? 1.0 / (2.0 * f) : 1.0 / (f * std::sqrt(2.0 * std::numbers::pi));
    const double se90 = std::sqrt(0.09 / options.members) / pdf90;
    const double se50 = std::sqrt(0.25 / options.members) / pdf50;
    const auto travel = [&](double e) {
      return StraightLeg::kDistance / (StraightLeg::kSpeed * (1.0 + e));
    };
    // dT/de = -T / (1 + e): an error of se in e is T se / (1 + e) in T; five of them.
    EXPECT_NEAR(*spread->arrival.p10, travel(e90), 5.0 * travel(e90) * se90 / (1.0 + e90));
    EXPECT_NEAR(*spread->arrival.p90, travel(-e90), 5.0 * travel(-e90) * se90 / (1.0 - e90));
    EXPECT_NEAR(*spread->arrival.p50, travel(0.0), 5.0 * travel(0.0) * se50);
    // Not vacuous: the spread is many standard errors wide.
    EXPECT_GT(travel(-e90) - travel(e90), 20.0 * travel(0.0) * se90);
  }
}

// A current along the leg scaled by c: T = d / (V + c w); turned 90 degrees it crosses the leg:
// T = d / sqrt(V^2 - (c w)^2).
TEST(EtaSpreadTest, ScaledAndRotatedUniformCurrentHaveTheClosedForm) {
  const double w = 0.1;
  const StraightLeg leg(Vec2(w, 0.0));
  EtaSpreadOptions options;
  options.members = 4;
  options.model = ZeroModel();
  options.model.current_scale = 1.5;
  Result<EtaSpread> spread = leg.Fly(options);
  ASSERT_TRUE(spread.ok()) << spread.status().ToString();
  EXPECT_NEAR(*spread->arrival.p50, StraightLeg::kDistance / (StraightLeg::kSpeed + 1.5 * w), 1e-3);
  options.model.rotation_deg = 90.0;
  spread = leg.Fly(options);
  ASSERT_TRUE(spread.ok());
  EXPECT_NEAR(
      *spread->arrival.p50,
      StraightLeg::kDistance / std::sqrt(StraightLeg::kSpeed * StraightLeg::kSpeed - 2.25 * w * w),
      1e-3);
  // Random scales: each member by its own c.
  options.model.rotation_deg = 0.0;
  options.model.current_scale = 1.0;
  options.model.current_scale_sd = 0.3;
  options.members = 200;
  spread = leg.Fly(options);
  ASSERT_TRUE(spread.ok());
  for (int i = 0; i < options.members; ++i) {
    const double c = DrawMemberErrors(options.model, options.seed, i).current_scale;
    EXPECT_NEAR(spread->member_arrivals[static_cast<std::size_t>(i)],
                StraightLeg::kDistance / (StraightLeg::kSpeed + c * w), 1e-3);
  }
}

TEST(EtaSpreadTest, SpreadGrowsWithThePerturbation) {
  const StraightLeg leg(Vec2(0.05, 0.02));
  double previous = 0.0;
  for (const double amplitude : {0.0, 0.01, 0.02, 0.04, 0.08}) {
    EtaSpreadOptions options;
    options.members = 200;
    options.seed = 5;
    options.model = ZeroModel();
    options.model.perturbation_mps = amplitude;
    options.model.perturbation_length = 20000.0;
    const Result<EtaSpread> spread = leg.Fly(options);
    ASSERT_TRUE(spread.ok()) << spread.status().ToString();
    ASSERT_EQ(spread->arrival.failed, 0);
    const double width = *spread->arrival.p90 - *spread->arrival.p10;
    if (amplitude == 0.0) {
      EXPECT_NEAR(width, 0.0, 1e-6 * leg.Plan());
    } else {
      EXPECT_GT(width, previous) << "amplitude " << amplitude;
    }
    previous = width;
  }
  EXPECT_GT(previous, 0.05 * leg.Plan());  // 0.08 m/s against 0.35 over ground: tens of percent
}

TEST(EtaSpreadTest, SameSeedSameSpreadOnAnyPool) {
  const StraightLeg leg(Vec2(0.05, 0.02));
  EtaSpreadOptions options;  // the default model: every error at once
  options.members = 64;
  options.seed = 42;
  const Result<EtaSpread> alone = leg.Fly(options);
  ThreadPool one(1);
  ThreadPool two(2);
  const Result<EtaSpread> on_one = leg.Fly(options, &one);
  const Result<EtaSpread> on_two = leg.Fly(options, &two);
  ASSERT_TRUE(alone.ok() && on_one.ok() && on_two.ok());
  EXPECT_EQ(alone->member_arrivals, on_one->member_arrivals);
  EXPECT_EQ(alone->member_arrivals, on_two->member_arrivals);
  EXPECT_EQ(*alone->arrival.p50, *on_two->arrival.p50);
  options.seed = 43;
  const Result<EtaSpread> other = leg.Fly(options, &two);
  ASSERT_TRUE(other.ok());
  EXPECT_NE(alone->member_arrivals, other->member_arrivals);
  // A member does not depend on how many there are.
  options.seed = 42;
  options.members = 10;
  const Result<EtaSpread> fewer = leg.Fly(options, &two);
  ASSERT_TRUE(fewer.ok());
  for (std::size_t i = 0; i < 10; ++i) {
    EXPECT_EQ(fewer->member_arrivals[i], alone->member_arrivals[i]);
  }
}

// A head current of 0.25 against 0.3 m/s: a member with V (1 + e) - 0.25 below a third of the
// plan's ground speed is slower than the time cap (3 x the plan's time), and below 0 cannot hold
// the line at all. Each member is judged by its own e; they rank last in the quantiles.
TEST(EtaSpreadTest, MembersThatCannotFlyAreCountedAndRankLast) {
  const StraightLeg leg(Vec2(-0.25, 0.0));
  EtaSpreadOptions options;
  options.members = 400;
  options.model = ZeroModel();
  options.model.speed_error = 0.3;
  const Result<EtaSpread> spread = leg.Fly(options);
  ASSERT_TRUE(spread.ok()) << spread.status().ToString();
  const double plan_ground = 0.05;
  int failed = 0;
  for (int i = 0; i < options.members; ++i) {
    const double ground =
        0.3 * DrawMemberErrors(options.model, options.seed, i).speed_factor - 0.25;
    const bool fails = ground < plan_ground / 3.0;
    failed += fails ? 1 : 0;
    const double t = spread->member_arrivals[static_cast<std::size_t>(i)];
    if (fails) {
      EXPECT_TRUE(std::isinf(t)) << "member " << i << " ground speed " << ground;
    } else {
      EXPECT_NEAR(t, StraightLeg::kDistance / ground, 1e-5 * StraightLeg::kDistance / ground);
    }
  }
  EXPECT_EQ(spread->arrival.failed, failed);
  // P(0.3 (1 + 0.3 z) - 0.25 < 0.05 / 3) = P(z < -0.37): about 36 %, so P90 is not flown.
  EXPECT_GT(spread->failed_fraction(), 0.25);
  EXPECT_LT(spread->failed_fraction(), 0.47);
  EXPECT_FALSE(spread->arrival.p90);
  EXPECT_TRUE(spread->arrival.p10);
  ASSERT_TRUE(spread->arrival.max);
  EXPECT_LT(*spread->arrival.max, 3.0 * leg.Plan());
}

TEST(EtaSpreadTest, AStopEndsTheSpreadAndSaysSo) {
  const StraightLeg leg(Vec2::Zero());
  EtaSpreadOptions options;
  options.members = 50;
  std::stop_source source;
  source.request_stop();
  const Result<EtaSpread> cancelled = FlyEtaSpread(leg.route, 0.0, leg.Plan(), leg.context, options,
                                                   nullptr, StopCondition(source.get_token()));
  ASSERT_TRUE(cancelled.ok());
  EXPECT_EQ(cancelled->finished, 0);
  EXPECT_EQ(cancelled->members, 50);
  EXPECT_EQ(cancelled->termination, Termination::kCancelled);
  EXPECT_FALSE(cancelled->arrival.p50);
  const Result<EtaSpread> late = FlyEtaSpread(
      leg.route, 0.0, leg.Plan(), leg.context, options, nullptr,
      StopCondition::WithDeadline(StopCondition::Clock::now() - std::chrono::seconds(1)));
  ASSERT_TRUE(late.ok());
  EXPECT_EQ(late->termination, Termination::kDeadline);
}

// The random field's documented statistics over many draws: E|w|^2 = A^2, and each component's
// correlation at lag r is exp(-r^2 / (2 L^2)).
TEST(EtaSpreadTest, RandomModesHaveTheDocumentedCovariance) {
  const double a = 0.1;
  const double length = 1000.0;
  const int draws = 4000;
  double sq = 0.0;
  double lag1 = 0.0;
  double lag2 = 0.0;
  double zero = 0.0;
  for (int k = 0; k < draws; ++k) {
    std::mt19937_64 rng(static_cast<std::uint64_t>(k) + 1);
    const RandomModes modes = RandomModes::Draw(a, length, 0.0, 64, rng);
    const Vec2 w0 = modes.Velocity(Vec2(0.0, 0.0), 0.0);
    sq += w0.squaredNorm();
    zero += w0.x() * w0.x();
    lag1 += w0.x() * modes.Velocity(Vec2(length, 0.0), 0.0).x();
    lag2 += w0.x() * modes.Velocity(Vec2(0.0, 2.0 * length), 0.0).x();
    EXPECT_LE(w0.norm(), modes.SpeedBound());
  }
  EXPECT_NEAR(sq / draws, a * a, 0.1 * a * a);
  EXPECT_NEAR(lag1 / zero, std::exp(-0.5), 0.06);
  EXPECT_NEAR(lag2 / zero, std::exp(-2.0), 0.06);
}

TEST(EtaSpreadTest, QuantilesInterpolateAndFailuresRankLast) {
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> a{4.0, 1.0, 3.0, 2.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0};
  const ArrivalSummary s = SummarizeArrivals(a);
  EXPECT_DOUBLE_EQ(*s.p10, 2.0);  // h = 10 * 0.1 = 1
  EXPECT_DOUBLE_EQ(*s.p50, 6.0);
  EXPECT_DOUBLE_EQ(*s.p90, 10.0);
  EXPECT_DOUBLE_EQ(*s.mean, 6.0);
  const std::vector<double> b{1.0, 2.0, 3.0, 4.0, inf};
  const ArrivalSummary t = SummarizeArrivals(b);
  EXPECT_EQ(t.failed, 1);
  EXPECT_DOUBLE_EQ(*t.p50, 3.0);
  EXPECT_FALSE(t.p90);  // h = 3.6: between 4 and the member that never arrives
  EXPECT_DOUBLE_EQ(*t.max, 4.0);
}

TEST(EtaSpreadTest, BadOptionsNameTheField) {
  const StraightLeg leg(Vec2::Zero());
  const auto message = [&](const EtaSpreadOptions& o) {
    const Result<EtaSpread> r = leg.Fly(o);
    return r.ok() ? std::string("ok") : r.status().message();
  };
  EtaSpreadOptions o;
  o.members = 0;
  EXPECT_THAT(message(o), HasSubstr("members:"));
  o = {};
  o.time_cap_factor = 1.0;
  EXPECT_THAT(message(o), HasSubstr("time_cap_factor:"));
  o = {};
  o.model.speed_error = -0.1;
  EXPECT_THAT(message(o), HasSubstr("speed_error: must be finite and >= 0 (got -0.1)"));
  o = {};
  o.model.rotation_deg = std::nan("");
  EXPECT_THAT(message(o), HasSubstr("rotation_deg: must be finite"));
  o = {};
  o.model.perturbation_length = 0.0;
  EXPECT_THAT(message(o), HasSubstr("perturbation_length: must be positive"));
  o = {};
  o.model.perturbation_modes = 0;
  EXPECT_THAT(message(o), HasSubstr("perturbation_modes:"));
  o = {};
  o.model.speed_distribution = SpeedErrorDistribution::kUniform;
  o.model.speed_error = 1.0;
  EXPECT_THAT(message(o), HasSubstr("speed_error: must be below 1"));
}

}  // namespace
}  // namespace zermelo::core
