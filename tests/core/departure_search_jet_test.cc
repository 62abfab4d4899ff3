// The departure search over a real planner: ZA*TVE on the meandering jet, case P1, on a coarse
// graph so that it stays fast in Debug.
#include <string>

#include <gtest/gtest.h>

#include "core/departure/departure_search.h"
#include "core/field/analytic_fields.h"
#include "core/graph/grid_graph.h"
#include "core/search/search.h"
#include "tests/support/jet_cases.h"

namespace zermelo::core {
namespace {

DepartureEvaluator JetEvaluator(const MeanderingJet& jet, const GridGraph& graph) {
  return [&jet, &graph](double t, const StopCondition& stop) -> Result<DepartureEvaluation> {
    SearchProblem problem;
    problem.graph = &graph;
    problem.field = &jet;
    problem.start = test_support::kJetP1.start;
    problem.goal = test_support::kJetP1.goal;
    problem.depart_time = t;
    problem.cost.speed = 0.5;
    const Result<SearchResult> result = Search(problem, SearchOptions{}, stop);
    if (!result.ok()) return result.status();
    switch (result->outcome) {
      case SearchOutcome::kReached:
        return DepartureEvaluation::Reached(result->travel_time);
      case SearchOutcome::kUnreachable:
        return DepartureEvaluation::Excluded("goal unreachable");
      case SearchOutcome::kStopped:
        break;
    }
    return Status(StatusCode::kCancelled, "search stopped");
  };
}

TEST(DepartureSearchJetTest, BestIsNoWorseThanAnySampleAndReproducible) {
  const MeanderingJet jet;
  const Result<GridGraph> graph = GridGraph::Create(jet.Domain(), 0.8, 3);
  ASSERT_TRUE(graph.ok()) << graph.status().ToString();
  const DepartureEvaluator evaluate = JetEvaluator(jet, *graph);
  DepartureOptions options;
  options.window_begin = 0.0;
  options.window_end = 4.0;
  options.step = 1.0;
  options.time_tolerance = 0.05;
  options.max_refine_evaluations = 8;
  ThreadPool pool(2);
  const Result<DepartureResult> result = OptimizeDeparture(evaluate, evaluate, options, &pool);
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  ASSERT_EQ(result->samples.size(), 5U);
  int feasible = 0;
  for (const DepartureSample& s : result->samples) {
    if (!s.travel_time) continue;
    ++feasible;
    EXPECT_LE(result->best_travel_time, *s.travel_time) << "sample at " << s.depart_time;
  }
  EXPECT_GT(feasible, 0);
  EXPECT_LE(static_cast<int>(result->refinements.size()), options.max_refine_evaluations);
  EXPECT_GE(result->best_depart_time, options.window_begin);
  EXPECT_LE(result->best_depart_time, options.window_end);
  // The best is a real search's answer: the planner gives it again from that departure.
  const Result<DepartureEvaluation> again = evaluate(result->best_depart_time, StopCondition());
  ASSERT_TRUE(again.ok() && again->travel_time.has_value());
  EXPECT_DOUBLE_EQ(*again->travel_time, result->best_travel_time);
}

}  // namespace
}  // namespace zermelo::core
