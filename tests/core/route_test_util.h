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
#include "tests/support/jet_cases.h"

namespace zermelo::core::test_util {

// A public case: T* is the exact optimum from optimal control (DESIGN.md, computed there
// independently by shooting and a boundary-value solver).
using RouteCase = test_support::JetCase;
using test_support::kJetCases;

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
  problem.depart_time = c.depart_time;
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
