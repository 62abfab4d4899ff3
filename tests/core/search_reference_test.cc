// TVE against an exhaustive reference: on graphs small enough to enumerate every simple path, the
// earliest arrival over all paths (each timed by chaining the same edge cost) must equal what the
// searches return. The field varies in time but stays slower than the vehicle, so every edge is
// feasible and waiting is never useful: the setting in which Dijkstra on arrival times is exact.
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/cost/edge_cost.h"
#include "core/search/search.h"
#include "tests/core/search_test_util.h"

namespace zermelo::core {
namespace {

class SwirlingField final : public CurrentField {
 public:
  Vec2 Velocity(const Vec2& p, double /*depth_m*/, double t) const override {
    return {0.25 * std::sin(p.x() + 0.7 * t), 0.2 * std::cos(1.3 * p.y() - 0.4 * t)};
  }
  CurrentSample VelocityAndGradient(const Vec2& p, double depth_m, double t) const override {
    CurrentSample s{Velocity(p, depth_m, t), {}};
    s.gradient.u_x = 0.25 * std::cos(p.x() + 0.7 * t);
    s.gradient.v_y = -0.26 * std::sin(1.3 * p.y() - 0.4 * t);
    return s;
  }
  double SpeedBound(const Box& /*area*/, const TimeWindow& /*window*/) const override {
    return std::hypot(0.25, 0.2);
  }
  Box Domain() const override { return {Vec2(0, 0), Vec2(3, 3)}; }
  TimeWindow Span() const override { return {-1e9, 1e9}; }
};

// Depth-first enumeration of every simple path, pruned only by the best arrival found so far
// (edge times are positive, so a longer prefix can never win).
class ExhaustiveReference {
 public:
  ExhaustiveReference(const GridGraph& graph, const CurrentField& field)
      : graph_(graph), probe_(field), cost_({.speed = 0.5}, probe_) {}

  double EarliestArrival(VertexId start, VertexId goal, double depart) {
    goal_ = goal;
    best_ = std::numeric_limits<double>::infinity();
    on_path_.assign(static_cast<std::size_t>(graph_.vertex_count()), false);
    Visit(start, depart);
    return best_;
  }
  std::uint64_t paths() const { return paths_; }

 private:
  void Visit(VertexId u, double time) {
    if (time >= best_) return;
    if (u == goal_) {
      best_ = time;
      ++paths_;
      return;
    }
    on_path_[static_cast<std::size_t>(u)] = true;
    for (int k = 0; k < static_cast<int>(graph_.offsets().size()); ++k) {
      const VertexId v = graph_.Neighbour(u, k);
      if (v < 0 || on_path_[static_cast<std::size_t>(v)]) continue;
      const std::optional<double> w =
          cost_.TravelTime(graph_.Position(u), graph_.Position(v), time);
      if (w) Visit(v, time + *w);
    }
    on_path_[static_cast<std::size_t>(u)] = false;
  }

  const GridGraph& graph_;
  FieldProbe probe_;
  EdgeCost cost_;
  VertexId goal_ = -1;
  double best_ = 0;
  std::vector<bool> on_path_;
  std::uint64_t paths_ = 0;
};

struct SmallGraph {
  double spacing;
  int sectors;
};

class SearchReferenceTest : public ::testing::TestWithParam<SmallGraph> {};

TEST_P(SearchReferenceTest, EveryExactMethodFindsTheEarliestArrivalOverAllPaths) {
  const SwirlingField field;
  const GridGraph graph =
      *GridGraph::Create(field.Domain(), GetParam().spacing, GetParam().sectors);
  ExhaustiveReference reference(graph, field);
  const VertexId last = static_cast<VertexId>(graph.vertex_count()) - 1;
  const std::array<std::pair<VertexId, VertexId>, 3> pairs = {
      {{0, last}, {last, 0}, {graph.nx() - 1, graph.Id(0, graph.ny() - 1)}}};
  for (const auto& [start, goal] : pairs) {
    for (double depart : {0.0, 2.0, 5.5}) {
      const double expected = reference.EarliestArrival(start, goal, depart) - depart;
      const test_util::Mission m{
          &field, &graph, nullptr, graph.Position(start), graph.Position(goal), depart};
      for (SearchMethod method :
           {SearchMethod::kTve, SearchMethod::kItve, SearchMethod::kAStarTve}) {
        const SearchResult r = test_util::RunSearch(m, method);
        ASSERT_EQ(r.outcome, SearchOutcome::kReached);
        EXPECT_NEAR(r.travel_time, expected, 1e-12 * expected)
            << SearchMethodName(method) << " depart " << depart;
      }
      // The pruned searches may miss the optimum, but never beat it.
      for (SearchMethod method : {SearchMethod::kZTve, SearchMethod::kZAStarTve}) {
        EXPECT_GE(test_util::RunSearch(m, method).travel_time, expected * (1 - 1e-12));
      }
    }
  }
  EXPECT_GT(reference.paths(), 9U);  // improvements found: the enumeration really branched
}

// 4 x 4 vertices with 8 neighbours, and 3 x 3 with 16: small enough to enumerate exhaustively.
INSTANTIATE_TEST_SUITE_P(SmallGrids, SearchReferenceTest,
                         ::testing::Values(SmallGraph{1.0, 1}, SmallGraph{1.5, 2}),
                         [](const ::testing::TestParamInfo<SmallGraph>& param_info) {
                           return std::to_string(param_info.param.sectors) + "Sectors";
                         });

}  // namespace
}  // namespace zermelo::core
