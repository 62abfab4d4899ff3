// The generated hard-case set (tests/support/jet_hard_cases.h): its properties, and its T* checked
// by methods that share nothing with core/control's solver. Under the sanitizers (10 to 30 times
// slower) every test runs on the subset kSanitizedIds, generated alone (each case has its own
// random stream), and the T* check skips the finest grid.
#include "tests/support/jet_hard_cases.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "core/control/zermelo_dynamics.h"
#include "core/graph/grid_graph.h"
#include "core/search/search.h"
#include "tests/support/sanitizers.h"

namespace zermelo::test_support {
namespace {

using core::Vec2;

constexpr std::array<int, 6> kSanitizedIds = {0, 7, 14, 21, 28, 35};  // one of each stratum

// The cases a test runs on: the whole fixed set, or the subset under the sanitizers.
std::vector<JetHardCase> CasesToCheck() {
  if (!kSanitized) return JetHardCases();
  std::vector<JetHardCase> cases;
  for (int id : kSanitizedIds) {
    const core::Result<JetHardCase> c = GenerateJetHardCase(kJetHardCaseSeed, id);
    EXPECT_TRUE(c.ok()) << c.status().ToString();
    if (c.ok()) cases.push_back(*c);
  }
  return cases;
}

bool SameCase(const JetHardCase& a, const JetHardCase& b) {
  return a.id == b.id && a.start == b.start && a.goal == b.goal && a.depart_time == b.depart_time &&
         a.crosses_core == b.crosses_core &&
         a.starts_in_strong_current == b.starts_in_strong_current && a.t_star == b.t_star &&
         a.initial_heading_rad == b.initial_heading_rad && a.stratum == b.stratum;
}

TEST(JetHardCasesTest, SetIsLargeStratifiedAndHasStrongCurrentStarts) {
  const std::vector<JetHardCase> cases = CasesToCheck();
  if (!kSanitized) {
    ASSERT_EQ(cases.size(), static_cast<std::size_t>(kJetHardCaseCount));
    EXPECT_GE(kJetHardCaseCount, 40);
  }
  const core::MeanderingJet jet;
  const auto& p = jet.parameters();
  const double period = 2.0 * std::numbers::pi / (p.k * p.c);
  int crossing = 0;
  int strong = 0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const JetHardCase& c = cases[i];
    SCOPED_TRACE(c.id);
    if (!kSanitized) {
      EXPECT_EQ(c.id, static_cast<int>(i));
    }
    EXPECT_EQ(c.stratum, c.id % 6);
    const double speed_at_start = jet.Velocity(c.start, 0.0, c.depart_time).norm();
    // The flags, recomputed from the field.
    const int start_side = AxisSide(jet, c.start, c.depart_time);
    const int goal_side = AxisSide(jet, c.goal, c.depart_time);
    EXPECT_EQ(c.crosses_core, start_side * goal_side == -1);
    EXPECT_EQ(c.starts_in_strong_current, speed_at_start >= 2.0 * kJetSpeed);
    if (c.stratum == 0 || c.stratum == 3) {
      EXPECT_TRUE(c.crosses_core);
    }
    if (c.stratum == 1 || c.stratum == 4) {
      EXPECT_TRUE(c.starts_in_strong_current);
    }
    if (c.stratum == 2) {
      EXPECT_GE(jet.Velocity(c.goal, 0.0, c.depart_time).norm(), kJetSpeed);
    }
    for (const Vec2& q : {c.start, c.goal}) {
      EXPECT_GE(q.x(), kEdgeMargin);
      EXPECT_LE(q.x(), 10.0 - kEdgeMargin);
      EXPECT_GE(q.y(), -4.0 + kEdgeMargin);
      EXPECT_LE(q.y(), 4.0 - kEdgeMargin);
    }
    EXPECT_GE((c.goal - c.start).norm(), kMinDistance);
    EXPECT_GE(c.depart_time, 0.0);
    EXPECT_LT(c.depart_time, period);
    // No plan beats the still-water-plus-fastest-current bound.
    EXPECT_GE(c.t_star, (c.goal - c.start).norm() / (kJetSpeed + jet.SpeedBound({}, {})));
    crossing += c.crosses_core ? 1 : 0;
    strong += c.starts_in_strong_current ? 1 : 0;
  }
  EXPECT_GE(3 * crossing, static_cast<int>(cases.size()));
  EXPECT_GE(strong, 1);
  std::printf("%zu cases: %d cross the core, %d start where |w| >= 2 V\n", cases.size(), crossing,
              strong);
}

TEST(JetHardCasesTest, GenerationIsAFunctionOfTheSeed) {
  const std::vector<JetHardCase> cases = CasesToCheck();
  for (const JetHardCase& c : cases) {
    const core::Result<JetHardCase> again = GenerateJetHardCase(kJetHardCaseSeed, c.id);
    ASSERT_TRUE(again.ok()) << again.status().ToString();
    EXPECT_TRUE(SameCase(c, *again)) << c.id;
  }
  // Another seed draws other cases.
  const core::Result<JetHardCase> other = GenerateJetHardCase(kJetHardCaseSeed + 1, 0);
  ASSERT_TRUE(other.ok()) << other.status().ToString();
  EXPECT_NE(other->start, cases.front().start);
  EXPECT_EQ(GenerateJetHardCases(kJetHardCaseSeed, 0).status().code(),
            core::StatusCode::kInvalidArgument);
}

// The optimal heading law flown from T*'s initial heading with a fixed-step classic RK4 (nothing
// shared with the solver's adaptive Dormand-Prince) reaches the goal at T*: T* is a real route.
TEST(JetHardCasesTest, TStarIsReachedByAnIndependentReflight) {
  const core::MeanderingJet jet;
  for (const JetHardCase& c : CasesToCheck()) {
    SCOPED_TRACE(c.id);
    core::NavigationState state{c.start, c.initial_heading_rad};
    const int steps = static_cast<int>(c.t_star / 2e-3) + 1;
    const double h = c.t_star / steps;
    const auto rate = [&](const core::NavigationState& s, double t) {
      return core::ZermeloRate(s, jet.VelocityAndGradient(s.position, 0.0, t), kJetSpeed);
    };
    const auto advance = [](const core::NavigationState& s, const core::NavigationRate& r,
                            double dt) {
      return core::NavigationState{s.position + dt * r.velocity,
                                   s.heading_rad + dt * r.heading_rate};
    };
    for (int i = 0; i < steps; ++i) {
      const double t = c.depart_time + i * h;
      const core::NavigationRate k1 = rate(state, t);
      const core::NavigationRate k2 = rate(advance(state, k1, 0.5 * h), t + 0.5 * h);
      const core::NavigationRate k3 = rate(advance(state, k2, 0.5 * h), t + 0.5 * h);
      const core::NavigationRate k4 = rate(advance(state, k3, h), t + h);
      state.position +=
          h / 6.0 * (k1.velocity + 2.0 * k2.velocity + 2.0 * k3.velocity + k4.velocity);
      state.heading_rad +=
          h / 6.0 *
          (k1.heading_rate + 2.0 * k2.heading_rate + 2.0 * k3.heading_rate + k4.heading_rate);
    }
    EXPECT_LT((state.position - c.goal).norm(), 1e-6);
  }
}

// Every graph route is a real route (each edge held at constant course, timed by EdgeCost), so
// none may beat T*: one that did would show the solver had missed a faster extremal. And as the
// grid is halved twice, the graph optimum (A*TVE: TVE's optimum, faster) closes in on T*.
TEST(JetHardCasesTest, TStarIsBelowEveryGraphOptimumAndTheFinerGridsApproachIt) {
  const core::MeanderingJet jet;
  std::vector<double> spacings = {0.4, 0.2, 0.1};
  if (kSanitized) spacings.pop_back();
  std::vector<core::GridGraph> graphs;
  for (double spacing : spacings) {
    core::Result<core::GridGraph> graph = core::GridGraph::Create(jet.Domain(), spacing, 3);
    ASSERT_TRUE(graph.ok());
    graphs.push_back(std::move(graph).value());
  }
  double coarse_excess = 0.0;
  double fine_excess = 0.0;
  int compared = 0;
  for (const JetHardCase& c : CasesToCheck()) {
    SCOPED_TRACE(c.id);
    std::vector<double> ratio;
    for (const core::GridGraph& graph : graphs) {
      core::SearchProblem problem;
      problem.graph = &graph;
      problem.field = &jet;
      problem.start = c.start;
      problem.goal = c.goal;
      problem.depart_time = c.depart_time;
      problem.cost.speed = kJetSpeed;
      core::SearchOptions options;
      options.method = core::SearchMethod::kAStarTve;
      const core::Result<core::SearchResult> result = core::Search(problem, options);
      ASSERT_TRUE(result.ok()) << result.status().ToString();
      if (result->outcome != core::SearchOutcome::kReached) {
        ratio.push_back(NAN);  // the coarse grid has no feasible route: nothing to compare
        continue;
      }
      // EdgeCost's relative tolerance is 1e-5 per edge.
      EXPECT_GE(result->travel_time, c.t_star * (1.0 - 1e-5)) << graph.spacing();
      ratio.push_back(result->travel_time / c.t_star);
    }
    std::printf("case %2d T* %9.5f graph/T*:", c.id, c.t_star);
    for (double r : ratio) std::printf(" %.4f", r);
    std::printf("\n");
    ASSERT_FALSE(std::isnan(ratio.back())) << "the finest grid reaches every goal";
    if (std::isnan(ratio.front())) continue;
    // Grids of different spacing join an off-grid start or goal to different stencils, so one
    // case may come out a little slower on the finer grid; not by more than half a percent.
    EXPECT_LE(ratio.back(), ratio.front() + 5e-3);
    coarse_excess += ratio.front() - 1.0;
    fine_excess += ratio.back() - 1.0;
    ++compared;
  }
  ASSERT_GT(compared, 0);
  std::printf("mean graph/T* - 1 over %d cases: %.4f at grid %.1f, %.4f at grid %.1f\n", compared,
              coarse_excess / compared, spacings.front(), fine_excess / compared, spacings.back());
  EXPECT_LE(fine_excess, 0.6 * coarse_excess);
}

}  // namespace
}  // namespace zermelo::test_support
