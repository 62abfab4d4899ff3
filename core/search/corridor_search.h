// Corridor ("pipe") search, paper section 2.2: a coarse search first, then a fine graph only in a
// corridor around the coarse path, then the fine search in it.
//
// The corridor is the set of points within `width` of the polyline start -> coarse path -> goal.
// Its fine graph is a GridGraph over the corridor's bounding box, clipped to problem.graph's
// bounds and anchored on problem.graph's lattice, so every corridor vertex is a vertex of the full
// fine graph and the corridor's edges are a subset of the full graph's edges. With an exact method
// (TVE, ITVE, A*TVE) the corridor's travel time is therefore never below the full search's; the
// Zermelo-pruned methods have no such guarantee in either direction.
// Thread-safety: all state is local to the call, as in Search().
#pragma once

#include <cstdint>

#include "core/common/status.h"
#include "core/common/stop_condition.h"
#include "core/search/search.h"

namespace zermelo::core {

struct CorridorOptions {
  double width = 0.0;           // half-width of the corridor around the coarse path, in field units
                                // (m for forecasts), > 0
  double coarse_spacing = 0.0;  // spacing of the coarse graph; 0 = 4 x the fine spacing
  int coarse_sectors = 0;       // 0 = the fine graph's sectors; else 1..8
  // INVALID_ARGUMENT naming the field, e.g. "width: must be positive (got 0)".
  Status Validate() const;
};

struct CorridorResult {
  SearchResult result;  // the fine search in the corridor (or the full one): the plan to use;
                        // its stats add up every search run, wall_s is the whole call's
  SearchResult coarse;  // the coarse search; its path starts and ends at start and goal moved
                        // onto the coarse grid's rectangle where they lie outside it
  std::int64_t fine_vertices = 0;    // vertices of the corridor's fine graph (its bounding box),
                                     // 0 when the coarse search found no route
  std::int64_t inside_vertices = 0;  // of those, the ones within `width` of the coarse path
  std::int64_t full_vertices = 0;    // of problem.graph, for comparison
  std::int64_t coarse_vertices = 0;  // of the coarse graph
  bool fell_back = false;  // the coarse graph or the corridor did not contain a route: the full
                           // fine search ran, and `result` is its answer
};

// `problem.graph` is the full fine graph: it sets the area, the fine spacing and the sectors.
// Builds the coarse graph over problem.graph's bounds and searches it; builds the corridor's fine
// graph, whose obstacles are problem.obstacles plus everything farther than `width` from the
// coarse path (a raster over the corridor's vertices: a segment is blocked where a point sampled
// along it every half spacing has its nearest vertex outside); searches it. When the coarse or
// the corridor search finds no route, falls back to the full fine search (fell_back), so that
// "unreachable" keeps meaning the fine graph cannot reach the goal.
// Errors: those of Search() for a bad problem or options, INVALID_ARGUMENT naming the field for
// bad corridor options, CANCELLED (the token) or DEADLINE_EXCEEDED (the deadline) when the stop
// fires before the answer.
Result<CorridorResult> CorridorSearch(const SearchProblem& problem, const SearchOptions& options,
                                      const CorridorOptions& corridor,
                                      const StopCondition& stop = {});

}  // namespace zermelo::core
