// The TVE family of time-varying Dijkstra searches (paper section 2.2), in one implementation.
//
// Edge weights are computed during the search from the arrival time d[u] (TVE). Switchable parts:
//   skip_non_improving  examine (u, v) only when d[u] < d[v] (ITVE);
//   heuristic           order by d + |x - x_goal| / (V + max current) (A*TVE); admissible, so the
//                       travel time equals TVE's;
//   zermelo             from the middle of the edge pi[u] -> u integrate Zermelo's heading
//                       equation to u and examine only the successor edges within +-angle of the
//                       optimal course over ground there (ZTVE), the cone widened per edge by how
//                       far the current's change along it can turn that course; open at the
//                       terminals (see SearchOptions).
// kZAStarTve uses all three. If the Zermelo pruning leaves the goal unreached, the search runs
// again without it (stats add up, `zermelo_fallback` says so): an unreachable goal is reported only
// when the unpruned graph cannot reach it either.
//
// Start and goal need not be vertices: a point off the grid becomes a terminal joined by straight
// edges to the stencil around its nearest vertex. The vehicle cannot wait: it always moves.
// Thread-safety: Search() keeps all its state local; run as many at once as there are threads.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string_view>
#include <vector>

#include "core/common/status.h"
#include "core/common/stop_condition.h"
#include "core/cost/edge_cost.h"
#include "core/field/current_field.h"
#include "core/graph/grid_graph.h"
#include "core/graph/obstacles.h"

namespace zermelo::core {

enum class SearchMethod { kTve, kItve, kAStarTve, kZTve, kZAStarTve };

// "tve", "itve", "atve", "ztve", "zatve".
std::string_view SearchMethodName(SearchMethod method);
std::optional<SearchMethod> ParseSearchMethod(std::string_view name);

struct SearchOptions {
  SearchMethod method = SearchMethod::kZAStarTve;
  // Half-width of the cone of successor edges kept by the Zermelo pruning, before widening. With
  // the fixed cone alone (widening 0), P2 needed 40 degrees at grid 0.4 and the generated hard
  // cases (tests/support/jet_hard_cases.h) lost up to 5.8x TVE's time at 45: the prediction fails
  // where an edge runs into or out of the jet. With the widening below, 25 degrees keeps P1-P3 at
  // TVE's optimum and the hard cases within 2.1 % of it (zermelo-hard-bench --half-angle-deg,
  // --widening).
  double zermelo_half_angle_rad = 0.4363323129985824;  // 25 degrees
  // The cone is widened, per successor edge of length L and direction e, by the angle through
  // which the current's change along the edge can turn the predicted ground velocity g at u:
  // asin(widening * L |grad w . e| / |g|), with no pruning at all where that ratio reaches 1.
  // Zermelo's course holds at u, not along an edge that runs into (or out of) a jet; and where the
  // current is near or above the vehicle's speed, |g| is small and a small change of the current
  // turns the course a lot. 0 keeps the fixed cone.
  double zermelo_widening = 1.5;
  // The graph's own geometry at the terminals, which no course prediction describes: after the
  // first edge the cone is a half-plane (that edge leaves in whatever direction the stencil or the
  // off-grid start's link offers), and edges into the goal's stencil are never pruned (the graph
  // reaches the goal only through it, turning as the grid dictates).
  bool zermelo_open_terminals = true;
  int zermelo_steps = 1;  // RK4 steps from the middle of the incoming edge to its end

  bool skip_non_improving() const { return method != SearchMethod::kTve; }
  bool heuristic() const {
    return method == SearchMethod::kAStarTve || method == SearchMethod::kZAStarTve;
  }
  bool zermelo() const {
    return method == SearchMethod::kZTve || method == SearchMethod::kZAStarTve;
  }
  Status Validate() const;
};

struct SearchProblem {
  const GridGraph* graph = nullptr;
  const CurrentField* field = nullptr;
  const ObstacleMap* obstacles = nullptr;  // optional
  Vec2 start = Vec2::Zero();
  Vec2 goal = Vec2::Zero();
  double depart_time = 0.0;
  double depth_m = 0.0;  // depth the current is sampled at
  EdgeCostOptions cost;
  // Optional: called from the searching thread every few dozen settled vertices with the count
  // settled so far in this search (for live progress; keep it cheap).
  std::function<void(std::uint64_t settled)> on_progress;
};

enum class SearchOutcome { kReached, kUnreachable, kStopped };
std::string_view SearchOutcomeName(SearchOutcome outcome);

struct PathPoint {
  Vec2 position = Vec2::Zero();
  double time = 0.0;  // arrival time
};

struct SearchStats {
  std::uint64_t cost_function_calls = 0;  // CFC
  std::uint64_t current_model_calls = 0;  // CMC
  std::uint64_t settled_vertices = 0;
  double wall_s = 0.0;
  bool zermelo_fallback = false;
};

struct SearchResult {
  SearchOutcome outcome = SearchOutcome::kUnreachable;
  std::vector<PathPoint> path;  // start to goal inclusive when reached, else empty
  double travel_time = 0.0;     // arrival at the goal minus departure, when reached
  SearchStats stats;
};

// Errors: INVALID_ARGUMENT for bad options or non-finite inputs, OUT_OF_RANGE for a start or goal
// outside the grid or the field's time span, or on an obstacle.
Result<SearchResult> Search(const SearchProblem& problem, const SearchOptions& options,
                            const StopCondition& stop = {});

}  // namespace zermelo::core
