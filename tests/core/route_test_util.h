// Shared set-up for the route tests: the jet cases of DESIGN.md and their graph paths.
#pragma once

#include <array>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>

#include "core/field/analytic_fields.h"
#include "core/graph/grid_graph.h"
#include "core/route/leg_flight.h"
#include "core/search/search.h"

namespace zermelo::core::test_util {

// A public case: T* is the exact optimum from optimal control (DESIGN.md, computed there
// independently by shooting and a boundary-value solver).
struct RouteCase {
  std::string_view name;
  Vec2 start;
  Vec2 goal;
  double depart;
  double t_star;
};

inline const std::array<RouteCase, 3> kJetCases = {{
    {"P1", {1.2, -2.0}, {8.8, 2.0}, 0.0, 8.518127515},
    {"P2", {8.8, 0.8}, {1.2, -0.8}, 0.0, 23.255552583},
    {"P3", {2.0, 3.6}, {7.6, -3.2}, 4.0, 11.438721795},
}};

inline FlightContext JetContext(const CurrentField& field) {
  FlightContext context;
  context.field = &field;
  context.cost.speed = 0.5;
  return context;
}

// The ZA*TVE path on the reference graph (grid 0.4, 3 sectors), empty when the search fails.
inline std::vector<PathPoint> JetGraphPath(const CurrentField& field, const RouteCase& c) {
  const Result<GridGraph> graph = GridGraph::Create(field.Domain(), 0.4, 3);
  EXPECT_TRUE(graph.ok());
  if (!graph.ok()) return {};
  SearchProblem problem;
  problem.graph = &*graph;
  problem.field = &field;
  problem.start = c.start;
  problem.goal = c.goal;
  problem.depart_time = c.depart;
  problem.cost.speed = 0.5;
  const Result<SearchResult> result = Search(problem, SearchOptions{});
  EXPECT_TRUE(result.ok()) << result.status().ToString();
  if (!result.ok() || result->outcome != SearchOutcome::kReached) return {};
  return result->path;
}

inline std::vector<Vec2> Positions(const std::vector<PathPoint>& path) {
  std::vector<Vec2> points;
  points.reserve(path.size());
  for (const PathPoint& p : path) points.push_back(p.position);
  return points;
}

}  // namespace zermelo::core::test_util
