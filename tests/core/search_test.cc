#include "core/search/search.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <stop_token>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "core/cost/edge_cost.h"
#include "core/graph/obstacles.h"
#include "tests/core/search_test_util.h"
#include "tests/support/jet_cases.h"

namespace zermelo::core {
namespace {

using test_util::kAllMethods;
using test_util::Mission;
using test_util::RunSearch;

const Box kSquare{Vec2(0, 0), Vec2(10, 10)};

TEST(SearchTest, StillWaterAlongAStencilDirectionIsDistanceOverSpeed) {
  const UniformCurrent still(Vec2::Zero(), kSquare);
  const GridGraph graph = *GridGraph::Create(kSquare, 0.5, 3);
  const Mission m{&still, &graph, nullptr, Vec2(1, 1), Vec2(7, 3)};  // along (3, 1)
  for (SearchMethod method : kAllMethods) {
    const SearchResult r = RunSearch(m, method);
    ASSERT_EQ(r.outcome, SearchOutcome::kReached) << SearchMethodName(method);
    EXPECT_NEAR(r.travel_time, std::sqrt(40.0) / 0.5, 1e-9) << SearchMethodName(method);
  }
}

TEST(SearchTest, StillWaterOffTheStencilIsAtMostTheStencilDetourLonger) {
  const UniformCurrent still(Vec2::Zero(), kSquare);
  const GridGraph graph = *GridGraph::Create(kSquare, 0.5, 3);
  const Mission m{&still, &graph, nullptr, Vec2(0.5, 0.5), Vec2(9.1, 3.3)};  // goal off the grid
  const double straight = (m.goal - m.start).norm() / 0.5;
  for (SearchMethod method : kAllMethods) {
    const SearchResult r = RunSearch(m, method);
    ASSERT_EQ(r.outcome, SearchOutcome::kReached);
    EXPECT_GE(r.travel_time, straight * (1 - 1e-12));
    // The widest gap of the 3-sector stencil is 18.4 degrees: a detour of at most 1/cos(9.2 deg).
    EXPECT_LE(r.travel_time, straight / std::cos(9.22 * M_PI / 180));
    EXPECT_TRUE(r.path.back().position.isApprox(m.goal));
  }
}

TEST(SearchTest, UniformCurrentMatchesClosedForm) {
  const Vec2 w(0.1, 0.05);
  const UniformCurrent uniform(w, kSquare);
  const GridGraph graph = *GridGraph::Create(kSquare, 0.5, 2);
  const Mission m{&uniform, &graph, nullptr, Vec2(1, 8), Vec2(7, 5)};  // along (2, -1)
  const Vec2 e = (m.goal - m.start).normalized();
  const double s = e.dot(w) + std::sqrt(std::pow(e.dot(w), 2) + 0.25 - w.squaredNorm());
  for (SearchMethod method : kAllMethods) {
    EXPECT_NEAR(RunSearch(m, method).travel_time, (m.goal - m.start).norm() / s, 1e-9);
  }
}

// Zermelo's closed-form extremal in the shear u = shear * y (Bryson and Ho): with
// tan(theta) = tan(theta0) - shear t, y and x follow from integrating dy/dtheta and dx/dtheta.
Vec2 ShearExtremalEnd(double shear, double speed, double theta0, double time) {
  const double theta = std::atan(std::tan(theta0) - shear * time);
  const auto sec = [](double a) { return 1.0 / std::cos(a); };
  const double y = (speed / shear) * (sec(theta0) - sec(theta));
  const double c = speed * sec(theta0);
  const auto antiderivative = [&](double a) {
    return -(c / shear) * std::tan(a) +
           (speed / (2 * shear)) * (sec(a) * std::tan(a) - std::log(sec(a) + std::tan(a)));
  };
  return {antiderivative(theta) - antiderivative(theta0), y};
}

TEST(SearchTest, ShearClosedFormAgreesWithDirectIntegration) {
  // Check the formula itself with RK4 on (x, y, theta) before trusting it as an oracle.
  const double shear = 0.1;
  const double speed = 0.5;
  const auto rate = [&](const Eigen::Vector3d& s) {
    return Eigen::Vector3d(shear * s.y() + speed * std::cos(s.z()), speed * std::sin(s.z()),
                           -shear * std::cos(s.z()) * std::cos(s.z()));
  };
  Eigen::Vector3d state(0, 0, 0.6);
  const double dt = 1e-3;
  for (int i = 0; i < 10000; ++i) {
    const Eigen::Vector3d k1 = rate(state);
    const Eigen::Vector3d k2 = rate(state + dt / 2 * k1);
    const Eigen::Vector3d k3 = rate(state + dt / 2 * k2);
    const Eigen::Vector3d k4 = rate(state + dt * k3);
    state += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  const Vec2 end = ShearExtremalEnd(shear, speed, 0.6, 10.0);
  EXPECT_NEAR(end.x(), state.x(), 1e-9);
  EXPECT_NEAR(end.y(), state.y(), 1e-9);
}

TEST(SearchTest, ShearIsNeverFasterThanZermelosOptimumAndClose) {
  const Box area{Vec2(-1, -2), Vec2(9, 4)};
  const LinearShear shear(0.0, 0.1, area);
  const GridGraph graph = *GridGraph::Create(area, 0.1, 3);
  const double optimum = 10.0;
  const Mission m{&shear, &graph, nullptr, Vec2(0, 0), ShearExtremalEnd(0.1, 0.5, 0.6, optimum)};
  for (SearchMethod method : kAllMethods) {
    const SearchResult r = RunSearch(m, method);
    ASSERT_EQ(r.outcome, SearchOutcome::kReached);
    EXPECT_GE(r.travel_time, optimum * (1 - 1e-9)) << SearchMethodName(method);
    EXPECT_LE(r.travel_time, optimum * 1.01) << SearchMethodName(method);
  }
}

using test_support::JetCase;
using test_support::kJetCases;
using test_support::kJetP1;  // T* from optimal control, the grid 0.4, 3-sector graph's optimum

TEST(SearchTest, JetExactMethodsReproduceTheGraphOptimum) {
  const MeanderingJet jet;
  const GridGraph graph = *GridGraph::Create(jet.Domain(), 0.4, 3);
  for (const JetCase& c : kJetCases) {
    const Mission m{&jet, &graph, nullptr, c.start, c.goal, c.depart_time};
    for (SearchMethod method : {SearchMethod::kTve, SearchMethod::kItve, SearchMethod::kAStarTve}) {
      const SearchResult r = RunSearch(m, method);
      ASSERT_EQ(r.outcome, SearchOutcome::kReached);
      // The table gives 6 decimals; the edge integration adds under 1e-6.
      EXPECT_NEAR(r.travel_time, c.graph_optimum, 2e-6) << SearchMethodName(method);
      EXPECT_GT(r.travel_time, c.t_star);
    }
  }
}

TEST(SearchTest, JetZermeloMethodsStayWithinHalfAPercentOfTve) {
  const MeanderingJet jet;
  const GridGraph graph = *GridGraph::Create(jet.Domain(), 0.4, 3);
  for (const JetCase& c : kJetCases) {
    const Mission m{&jet, &graph, nullptr, c.start, c.goal, c.depart_time};
    const SearchResult tve = RunSearch(m, SearchMethod::kTve);
    // ZA*TVE needs at most a fifth of TVE's cost function calls (the paper's figure); ZTVE alone
    // 0.4 (a quarter with the fixed 45-degree cone, which lost the hard cases: the widened cone
    // with open terminals costs ZTVE up to 0.35 of TVE's calls here, ZA*TVE 0.200).
    for (const auto& [method, cfc_fraction] :
         {std::pair{SearchMethod::kZTve, 0.4}, std::pair{SearchMethod::kZAStarTve, 0.2}}) {
      const SearchResult r = RunSearch(m, method);
      ASSERT_EQ(r.outcome, SearchOutcome::kReached);
      EXPECT_GE(r.travel_time, tve.travel_time * (1 - 1e-9));
      EXPECT_LE(r.travel_time, tve.travel_time * 1.005);
      const double ratio = static_cast<double>(r.stats.cost_function_calls) /
                           static_cast<double>(tve.stats.cost_function_calls);
      std::printf("%s %s CFC ratio %.4f\n", std::string(c.name).c_str(),
                  std::string(SearchMethodName(method)).c_str(), ratio);
      EXPECT_LE(ratio, cfc_fraction) << SearchMethodName(method);
    }
  }
}

TEST(SearchTest, AStarEqualsTveOnManyJetMissions) {
  const MeanderingJet jet;
  const GridGraph graph = *GridGraph::Create(jet.Domain(), 0.4, 2);
  int reached = 0;
  for (int k = 0; k < 12; ++k) {
    const Vec2 start(0.4 * (1 + (7 * k) % 23), -4 + 0.4 * (1 + (5 * k) % 19));
    const Vec2 goal(0.4 * (1 + (11 * k + 5) % 23), -4 + 0.4 * (1 + (13 * k + 3) % 19));
    const Mission m{&jet, &graph, nullptr, start, goal, 0.7 * k};
    const SearchResult tve = RunSearch(m, SearchMethod::kTve);
    const SearchResult astar = RunSearch(m, SearchMethod::kAStarTve);
    ASSERT_EQ(tve.outcome, astar.outcome);
    if (tve.outcome != SearchOutcome::kReached) continue;
    ++reached;
    EXPECT_NEAR(astar.travel_time, tve.travel_time, 1e-9 * tve.travel_time);
    EXPECT_LE(astar.stats.settled_vertices, tve.stats.settled_vertices);
  }
  EXPECT_GE(reached, 8);
}

TEST(SearchTest, PathTimesAreTheEdgeTimesChained) {
  const MeanderingJet jet;
  const GridGraph graph = *GridGraph::Create(jet.Domain(), 0.4, 3);
  const JetCase& c = kJetCases[0];
  const SearchResult r =
      RunSearch({&jet, &graph, nullptr, c.start, c.goal, c.depart_time}, SearchMethod::kZAStarTve);
  ASSERT_EQ(r.outcome, SearchOutcome::kReached);
  ASSERT_GE(r.path.size(), 2U);
  EXPECT_EQ(r.path.front().position, c.start);
  EXPECT_EQ(r.path.front().time, c.depart_time);
  EXPECT_EQ(r.path.back().position, c.goal);
  EXPECT_DOUBLE_EQ(r.path.back().time - c.depart_time, r.travel_time);
  FieldProbe probe(jet);
  EdgeCost cost({.speed = 0.5}, probe);
  for (std::size_t i = 1; i < r.path.size(); ++i) {
    const auto& a = r.path[i - 1];
    const auto& b = r.path[i];
    EXPECT_NEAR(a.time + *cost.TravelTime(a.position, b.position, a.time), b.time, 1e-12);
  }
}

TEST(SearchTest, ObstaclesAreRespectedAlongWholeLegs) {
  const UniformCurrent still(Vec2::Zero(), kSquare);
  const GridGraph graph = *GridGraph::Create(kSquare, 0.25, 3);
  const DiscObstacles island({{Vec2(5, 5), 1.3}});
  const Mission m{&still, &graph, &island, Vec2(1, 5), Vec2(9, 5)};
  for (SearchMethod method : kAllMethods) {
    const SearchResult r = RunSearch(m, method);
    ASSERT_EQ(r.outcome, SearchOutcome::kReached);
    EXPECT_GT(r.travel_time, 8.0 / 0.5);
    for (std::size_t i = 1; i < r.path.size(); ++i) {
      EXPECT_GT(DistanceToSegment(Vec2(5, 5), r.path[i - 1].position, r.path[i].position), 1.3);
    }
  }
}

TEST(SearchTest, GoalWalledInIsUnreachableForEveryMethod) {
  const UniformCurrent still(Vec2::Zero(), kSquare);
  const GridGraph graph = *GridGraph::Create(kSquare, 0.5, 3);
  std::vector<Disc> ring;
  for (int k = 0; k < 64; ++k) {
    const double a = 2 * M_PI * k / 64;
    ring.push_back({Vec2(7, 7) + 1.5 * Vec2(std::cos(a), std::sin(a)), 0.2});
  }
  const DiscObstacles wall(ring);
  const Mission m{&still, &graph, &wall, Vec2(1, 1), Vec2(7, 7)};
  for (SearchMethod method : kAllMethods) {
    const SearchResult r = RunSearch(m, method);
    EXPECT_EQ(r.outcome, SearchOutcome::kUnreachable) << SearchMethodName(method);
    EXPECT_TRUE(r.path.empty());
  }
  EXPECT_TRUE(RunSearch(m, SearchMethod::kZAStarTve).stats.zermelo_fallback);
}

TEST(SearchTest, HeadCurrentStrongerThanTheVehicleIsUnreachable) {
  const UniformCurrent river(Vec2(1.0, 0), kSquare);
  const GridGraph graph = *GridGraph::Create(kSquare, 0.5, 3);
  const SearchResult r =
      RunSearch({&river, &graph, nullptr, Vec2(9, 5), Vec2(1, 5)}, SearchMethod::kTve);
  EXPECT_EQ(r.outcome, SearchOutcome::kUnreachable);
  // Only the few vertices downstream, east of the start near the edge of the grid, are reached.
  EXPECT_LT(r.stats.settled_vertices, 10U);
}

TEST(SearchTest, ResultsAreDeterministic) {
  const MeanderingJet jet;
  const GridGraph graph = *GridGraph::Create(jet.Domain(), 0.2, 3);
  const Mission m{&jet, &graph, nullptr, kJetP1.start, kJetP1.goal, kJetP1.depart_time};
  const SearchResult a = RunSearch(m, SearchMethod::kZAStarTve);
  const SearchResult b = RunSearch(m, SearchMethod::kZAStarTve);
  EXPECT_EQ(a.travel_time, b.travel_time);
  EXPECT_EQ(a.stats.cost_function_calls, b.stats.cost_function_calls);
  EXPECT_EQ(a.stats.current_model_calls, b.stats.current_model_calls);
  ASSERT_EQ(a.path.size(), b.path.size());
  for (std::size_t i = 0; i < a.path.size(); ++i) {
    EXPECT_EQ(a.path[i].position, b.path[i].position);
    EXPECT_EQ(a.path[i].time, b.path[i].time);
  }
}

TEST(SearchTest, StopConditionIsHonoured) {
  const MeanderingJet jet;
  const GridGraph graph = *GridGraph::Create(jet.Domain(), 0.05, 3);
  const Mission m{&jet, &graph, nullptr, kJetP1.start, kJetP1.goal, kJetP1.depart_time};
  std::stop_source cancelled;
  cancelled.request_stop();
  const SearchResult r = RunSearch(m, SearchMethod::kTve, StopCondition(cancelled.get_token()));
  EXPECT_EQ(r.outcome, SearchOutcome::kStopped);
  EXPECT_TRUE(r.path.empty());
  EXPECT_LE(r.stats.settled_vertices, 64U);  // polled every 64 vertices

  const auto past = StopCondition::Clock::now() - std::chrono::seconds(1);
  const SearchResult late =
      RunSearch(m, SearchMethod::kZAStarTve, StopCondition::WithDeadline(past));
  EXPECT_EQ(late.outcome, SearchOutcome::kStopped);
  EXPECT_FALSE(late.stats.zermelo_fallback);  // a stop is not a reason to search again
}

TEST(SearchTest, BadInputsAreErrorsThatNameTheField) {
  const MeanderingJet jet;
  const GridGraph graph = *GridGraph::Create(jet.Domain(), 0.4, 3);
  const DiscObstacles island({{Vec2(5, 0), 0.5}});
  SearchProblem problem;
  problem.graph = &graph;
  problem.field = &jet;
  problem.start = kJetP1.start;
  problem.goal = kJetP1.goal;

  SearchProblem outside = problem;
  outside.start = Vec2(-1, 0);
  Result<SearchResult> r = Search(outside, {});
  EXPECT_EQ(r.status().code(), StatusCode::kOutOfRange);
  EXPECT_NE(r.status().message().find("start"), std::string::npos);

  SearchProblem nan_goal = problem;
  nan_goal.goal = Vec2(std::nan(""), 0);
  r = Search(nan_goal, {});
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(r.status().message().find("goal"), std::string::npos);

  SearchProblem on_island = problem;
  on_island.obstacles = &island;
  on_island.goal = Vec2(5.1, 0.1);
  EXPECT_EQ(Search(on_island, {}).status().code(), StatusCode::kInvalidArgument);

  SearchProblem slow = problem;
  slow.cost.speed = -0.5;
  r = Search(slow, {});
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(r.status().message().find("speed"), std::string::npos);
}

TEST(SearchMethodTest, NamesRoundTrip) {
  for (SearchMethod method : kAllMethods) {
    EXPECT_EQ(ParseSearchMethod(SearchMethodName(method)), method);
  }
  EXPECT_FALSE(ParseSearchMethod("dijkstra").has_value());
}

}  // namespace
}  // namespace zermelo::core
