// Shared set-up for the search tests: one call from field and points to a search result.
#pragma once

#include <array>

#include <gtest/gtest.h>

#include "core/field/analytic_fields.h"
#include "core/search/search.h"

namespace zermelo::core::test_util {

constexpr std::array<SearchMethod, 5> kAllMethods = {SearchMethod::kTve, SearchMethod::kItve,
                                                     SearchMethod::kAStarTve, SearchMethod::kZTve,
                                                     SearchMethod::kZAStarTve};

struct Mission {
  const CurrentField* field = nullptr;
  const GridGraph* graph = nullptr;
  const ObstacleMap* obstacles = nullptr;
  Vec2 start = Vec2::Zero();
  Vec2 goal = Vec2::Zero();
  double depart = 0.0;
  double speed = 0.5;
};

inline SearchResult RunSearch(const Mission& m, SearchMethod method,
                              const StopCondition& stop = {}) {
  SearchProblem problem;
  problem.graph = m.graph;
  problem.field = m.field;
  problem.obstacles = m.obstacles;
  problem.start = m.start;
  problem.goal = m.goal;
  problem.depart_time = m.depart;
  problem.cost.speed = m.speed;
  SearchOptions options;
  options.method = method;
  Result<SearchResult> result = Search(problem, options, stop);
  EXPECT_TRUE(result.ok()) << result.status().ToString();
  return result.ok() ? std::move(result).value() : SearchResult{};
}

}  // namespace zermelo::core::test_util
