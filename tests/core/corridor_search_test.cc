#include "core/search/corridor_search.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <stop_token>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/field/analytic_fields.h"
#include "core/graph/obstacles.h"
#include "core/search/search.h"
#include "tests/support/jet_cases.h"

namespace zermelo::core {
namespace {

const Vec2 kP1Start = test_support::kJetP1.start;
const Vec2 kP1Goal = test_support::kJetP1.goal;
constexpr double kSpeed = 0.5;

SearchProblem MakeProblem(const CurrentField& field, const GridGraph& graph, const Vec2& start,
                          const Vec2& goal, const ObstacleMap* obstacles = nullptr) {
  SearchProblem problem;
  problem.graph = &graph;
  problem.field = &field;
  problem.obstacles = obstacles;
  problem.start = start;
  problem.goal = goal;
  problem.cost.speed = kSpeed;
  return problem;
}

SearchOptions Method(SearchMethod method) {
  SearchOptions options;
  options.method = method;
  return options;
}

CorridorOptions Width(double width) {
  CorridorOptions corridor;
  corridor.width = width;
  return corridor;
}

// Distance from p to the polyline start -> coarse path -> goal, the corridor's centre line.
double DistanceToCoarsePath(const CorridorResult& r, const SearchProblem& problem, const Vec2& p) {
  std::vector<Vec2> line{problem.start};
  for (const PathPoint& q : r.coarse.path) line.push_back(q.position);
  line.push_back(problem.goal);
  double best = (p - line.front()).norm();
  for (std::size_t s = 0; s + 1 < line.size(); ++s) {
    best = std::min(best, DistanceToSegment(p, line[s], line[s + 1]));
  }
  return best;
}

// The largest distance to the coarse path of 16 points along each leg of `path`.
double FarthestFromCoarsePath(const CorridorResult& r, const SearchProblem& problem,
                              const std::vector<PathPoint>& path) {
  double farthest = 0.0;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    for (int s = 0; s <= 16; ++s) {
      const Vec2 p = path[k].position + (path[k + 1].position - path[k].position) * (s / 16.0);
      farthest = std::max(farthest, DistanceToCoarsePath(r, problem, p));
    }
  }
  return farthest;
}

// The jet's P1 at fine grid 0.2 with an exact method (A*TVE), and its full fine search (once).
class CorridorJetTest : public ::testing::Test {
 protected:
  // Unreached (and the tests' assertions fail) when the search returns an error.
  static const SearchResult& Full() {
    static const SearchResult kFull = [] {
      const Result<SearchResult> r = Search(Problem(), kOptions);
      return r.ok() ? *r : SearchResult{};
    }();
    return kFull;
  }
  static const GridGraph& Graph() {
    static const GridGraph kGraph = *GridGraph::Create(MeanderingJet().Domain(), 0.2, 3);
    return kGraph;
  }
  static SearchProblem Problem() {
    static const MeanderingJet kJet;
    return MakeProblem(kJet, Graph(), kP1Start, kP1Goal);
  }
  static CorridorResult RunCorridor(double width) {
    Result<CorridorResult> r = CorridorSearch(Problem(), kOptions, Width(width));
    EXPECT_TRUE(r.ok()) << r.status().ToString();
    return r.ok() ? *r : CorridorResult{};
  }

  static inline const SearchOptions kOptions = Method(SearchMethod::kAStarTve);
};

TEST_F(CorridorJetTest, CorridorsHoldingTheOptimumReturnItsTravelTime) {
  ASSERT_EQ(Full().outcome, SearchOutcome::kReached);
  const double h = Graph().spacing();
  for (const double width : {1.0, 2.0}) {
    const CorridorResult r = RunCorridor(width);
    ASSERT_EQ(r.result.outcome, SearchOutcome::kReached) << width;
    ASSERT_EQ(r.coarse.outcome, SearchOutcome::kReached) << width;
    EXPECT_FALSE(r.fell_back) << width;
    // Why the optimum is inside: every point of the full optimum lies within width - h of the
    // coarse path, so every sample of its edges has its nearest vertex (at most 0.71 h away)
    // within the width. Its edges are all corridor edges, and A*TVE is exact over the corridor's
    // subset of the full graph's edges: it returns the same travel time.
    ASSERT_LE(FarthestFromCoarsePath(r, Problem(), Full().path), width - h) << width;
    EXPECT_NEAR(r.result.travel_time, Full().travel_time, 1e-9) << width;
    EXPECT_GT(r.result.stats.cost_function_calls, r.coarse.stats.cost_function_calls) << width;
    EXPECT_EQ(r.full_vertices, Graph().vertex_count());
    EXPECT_LT(r.inside_vertices, r.full_vertices) << width;
    // At width 1 the corridor saves cost calls. At width 2 its box is the whole graph and A*
    // seldom strays beyond the corridor anyway: the coarse search's calls make it dearer
    // (measured 7387 against 6878), so no such claim is made there.
    if (width == 1.0) {
      EXPECT_LT(r.result.stats.cost_function_calls, Full().stats.cost_function_calls);
      EXPECT_LT(r.fine_vertices, r.full_vertices);
    }
  }
}

TEST_F(CorridorJetTest, NarrowCorridorsAreNeverFasterThanTheFullSearch) {
  ASSERT_EQ(Full().outcome, SearchOutcome::kReached);
  for (const double width : {0.25, 0.5, 1.0}) {
    const CorridorResult r = RunCorridor(width);
    ASSERT_EQ(r.result.outcome, SearchOutcome::kReached) << width;
    EXPECT_FALSE(r.fell_back) << width;
    // The full search is optimal over a superset of the corridor's edges.
    EXPECT_GE(r.result.travel_time, Full().travel_time - 1e-9) << width;
    EXPECT_LE(r.inside_vertices, r.fine_vertices) << width;
    EXPECT_LT(r.result.stats.cost_function_calls, Full().stats.cost_function_calls) << width;
  }
}

TEST_F(CorridorJetTest, FinePathStaysInTheCorridorOnTheFullLattice) {
  for (const double width : {0.25, 1.0}) {
    const CorridorResult r = RunCorridor(width);
    ASSERT_EQ(r.result.outcome, SearchOutcome::kReached) << width;
    const std::vector<PathPoint>& path = r.result.path;
    EXPECT_LE(FarthestFromCoarsePath(r, Problem(), path), width + Graph().spacing()) << width;
    EXPECT_EQ(path.front().position, Problem().start);
    EXPECT_EQ(path.back().position, Problem().goal);
    const double h = Graph().spacing();
    for (std::size_t k = 1; k + 1 < path.size(); ++k) {
      const Vec2 cell = (path[k].position - Graph().origin()) / h;
      EXPECT_NEAR(cell.x(), std::round(cell.x()), 1e-9) << width << " point " << k;
      EXPECT_NEAR(cell.y(), std::round(cell.y()), 1e-9) << width << " point " << k;
      EXPECT_TRUE(Graph().Bounds().Contains(path[k].position));
    }
    for (std::size_t k = 1; k < path.size(); ++k) EXPECT_GT(path[k].time, path[k - 1].time);
  }
}

TEST_F(CorridorJetTest, StopReportsCancelledOrDeadlineExceeded) {
  std::stop_source source;
  source.request_stop();
  Result<CorridorResult> r =
      CorridorSearch(Problem(), kOptions, Width(1.0), StopCondition(source.get_token()));
  EXPECT_EQ(r.status().code(), StatusCode::kCancelled);
  const auto past = StopCondition::Clock::now() - std::chrono::seconds(1);
  r = CorridorSearch(Problem(), kOptions, Width(1.0), StopCondition::WithDeadline(past));
  EXPECT_EQ(r.status().code(), StatusCode::kDeadlineExceeded);
}

// Two walls of discs leave a channel along y = 0.2 of half-width 0.15, 1.6 long: the fine rows
// y = 0.1, 0.2, 0.3 pass it, the coarse rows (y = 0, 0.4) lie in the walls, and no coarse edge
// (at most 1.2 long in x) spans it.
std::vector<Disc> ChannelWalls() {
  std::vector<Disc> discs;
  for (int s = 0; s <= 12; ++s) {  // the walls' faces, y in [0.35, 0.75] and [-0.35, 0.05]
    const double x = 1.4 + 0.1 * s;
    discs.push_back({Vec2(x, 0.55), 0.2});
    discs.push_back({Vec2(x, -0.15), 0.2});
  }
  for (int i = 0; i < 3; ++i) {  // their bodies, to beyond the graph's edges at y = -2 and 2
    for (int k = 0; k < 4; ++k) {
      const double x = 1.5 + 0.5 * i;
      discs.push_back({Vec2(x, 0.9 + 0.5 * k), 0.4});
      discs.push_back({Vec2(x, -0.5 - 0.5 * k), 0.4});
    }
  }
  return discs;
}

TEST(CorridorSearchTest, NarrowGapTheCoarseGraphSkipsFallsBackAndReaches) {
  const Box area{Vec2(0, -2), Vec2(4, 2)};
  const UniformCurrent still(Vec2::Zero(), area);
  const GridGraph graph = *GridGraph::Create(area, 0.1, 3);
  const DiscObstacles walls(ChannelWalls());
  const SearchProblem problem = MakeProblem(still, graph, Vec2(0.5, 0.2), Vec2(3.5, 0.2), &walls);
  const SearchOptions options = Method(SearchMethod::kZAStarTve);
  Result<CorridorResult> r = CorridorSearch(problem, options, Width(0.5));
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_EQ(r->coarse.outcome, SearchOutcome::kUnreachable);
  EXPECT_TRUE(r->fell_back);
  ASSERT_EQ(r->result.outcome, SearchOutcome::kReached);
  // Still water, the straight line through the channel: distance over speed.
  EXPECT_NEAR(r->result.travel_time, 3.0 / kSpeed, 1e-9);
  const Result<SearchResult> full = Search(problem, options);
  ASSERT_TRUE(full.ok());
  EXPECT_EQ(r->result.travel_time, full->travel_time);
  EXPECT_EQ(r->result.stats.cost_function_calls,
            r->coarse.stats.cost_function_calls + full->stats.cost_function_calls);
}

TEST(CorridorSearchTest, UnreachableGoalStaysUnreachable) {
  const Box area{Vec2(0, 0), Vec2(4, 4)};
  const UniformCurrent still(Vec2::Zero(), area);
  const GridGraph graph = *GridGraph::Create(area, 0.2, 3);
  std::vector<Disc> ring;  // closed: neighbouring discs overlap
  for (int k = 0; k < 30; ++k) {
    const double a = 2.0 * std::numbers::pi * k / 30.0;
    ring.push_back({Vec2(3.0 + 0.6 * std::cos(a), 3.0 + 0.6 * std::sin(a)), 0.1});
  }
  const DiscObstacles fence(ring);
  const SearchProblem problem = MakeProblem(still, graph, Vec2(0.6, 0.6), Vec2(3, 3), &fence);
  Result<CorridorResult> r = CorridorSearch(problem, Method(SearchMethod::kZAStarTve), Width(1.0));
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_EQ(r->result.outcome, SearchOutcome::kUnreachable);
  EXPECT_TRUE(r->fell_back);
  EXPECT_TRUE(r->result.path.empty());
}

TEST(CorridorSearchTest, GoalBeyondTheCoarseGridIsReachedAtItsOwnPoint) {
  const Box area{Vec2(0, 0), Vec2(10, 8)};
  const UniformCurrent still(Vec2::Zero(), area);
  const GridGraph graph = *GridGraph::Create(area, 0.2, 3);
  CorridorOptions corridor = Width(0.5);
  corridor.coarse_spacing = 0.6;  // its grid stops at x = 9.6, y = 7.8
  const SearchProblem problem = MakeProblem(still, graph, Vec2(1, 1), Vec2(9.9, 7.9));
  Result<CorridorResult> r = CorridorSearch(problem, Method(SearchMethod::kAStarTve), corridor);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  ASSERT_EQ(r->result.outcome, SearchOutcome::kReached);
  EXPECT_FALSE(r->fell_back);
  EXPECT_EQ(r->result.path.back().position, problem.goal);
  EXPECT_GE(r->result.travel_time, (problem.goal - problem.start).norm() / kSpeed * (1 - 1e-12));
  const Result<SearchResult> full = Search(problem, Method(SearchMethod::kAStarTve));
  ASSERT_TRUE(full.ok());
  EXPECT_GE(r->result.travel_time, full->travel_time - 1e-9);
}

TEST(CorridorSearchTest, ValidateNamesTheField) {
  EXPECT_EQ(CorridorOptions{}.Validate().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(CorridorOptions{}.Validate().message(), "width: must be a positive number (got 0)");
  EXPECT_EQ(Width(std::nan("")).Validate().message().rfind("width:", 0), 0U);
  EXPECT_EQ(Width(INFINITY).Validate().message().rfind("width:", 0), 0U);
  CorridorOptions bad_spacing = Width(1.0);
  bad_spacing.coarse_spacing = -0.4;
  EXPECT_EQ(bad_spacing.Validate().message().rfind("coarse_spacing:", 0), 0U);
  CorridorOptions bad_sectors = Width(1.0);
  bad_sectors.coarse_sectors = 9;
  EXPECT_EQ(bad_sectors.Validate().message().rfind("coarse_sectors:", 0), 0U);
  EXPECT_NE(bad_sectors.Validate().message().find("(got 9)"), std::string::npos);
  EXPECT_TRUE(Width(1.0).Validate().ok());
}

TEST(CorridorSearchTest, BadProblemsAreSearchsOwnErrors) {
  const MeanderingJet jet;
  const GridGraph graph = *GridGraph::Create(jet.Domain(), 0.4, 3);
  SearchProblem outside = MakeProblem(jet, graph, Vec2(-1, 0), kP1Goal);
  const Result<SearchResult> expected = Search(outside, {});
  const Result<CorridorResult> r = CorridorSearch(outside, {}, Width(1.0));
  EXPECT_EQ(r.status().code(), StatusCode::kOutOfRange);
  EXPECT_EQ(r.status().message(), expected.status().message());

  SearchProblem nan_depart = MakeProblem(jet, graph, kP1Start, kP1Goal);
  nan_depart.depart_time = std::nan("");
  EXPECT_EQ(CorridorSearch(nan_depart, {}, Width(1.0)).status().code(),
            StatusCode::kInvalidArgument);
  SearchOptions bad_angle;
  bad_angle.zermelo_half_angle_rad = -1.0;
  EXPECT_EQ(CorridorSearch(MakeProblem(jet, graph, kP1Start, kP1Goal), bad_angle, Width(1.0))
                .status()
                .code(),
            StatusCode::kInvalidArgument);
  EXPECT_EQ(CorridorSearch(MakeProblem(jet, graph, kP1Start, kP1Goal), {}, Width(-1.0))
                .status()
                .message()
                .rfind("width:", 0),
            0U);
}

}  // namespace
}  // namespace zermelo::core
