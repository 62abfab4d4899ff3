// The geometry of a mission: its field in a planar frame, its land, and the graphs of its legs.
//
// For a forecast the frame is a LocalFrame centred on the mission, the field a GriddedCurrentField
// built over the mission's area only (all its points, widened by a margin so routes can swing
// wide), averaged over the dive band when the request has one (a band reaching below the
// forecast's deepest level adds a warning to the world, which the plan carries: the currents there
// are held at that level's values, dive_profile.h), and held past its last step when asked. For an
// analytic field the frame is the field's own.
#pragma once

#include <memory>
#include <vector>

#include "core/common/status.h"
#include "core/common/vec2.h"
#include "core/graph/grid_graph.h"
#include "core/mission/mission.h"

namespace zermelo::core {

struct MissionGeometry {
  std::shared_ptr<const MissionWorld> world;
  Vec2 start = Vec2::Zero();  // in the world's planar frame
  std::vector<Vec2> goals;
  bool geographic = false;
};

// Validates the request's points (inside the field, on water) and builds the world.
// INVALID_ARGUMENT naming "start" or "goals[k]", or the source's errors.
Result<MissionGeometry> BuildMissionGeometry(const MissionRequest& request);

// The graph of one leg with `spacing`: the field's whole domain for an analytic field (so the
// grid is anchored as DESIGN.md's reference graph), else the leg's box widened by the margin and
// clipped to the field. INVALID_ARGUMENT naming "grid_spacing" when it exceeds max_vertices or a
// leg end lies beyond the last vertex.
Result<GridGraph> BuildLegGraph(const MissionGeometry& geometry, const Vec2& from, const Vec2& to,
                                double spacing, int sectors, double max_vertices);

// The point in the request's terms: (lon_deg, lat_deg) for a geographic mission, else (x, y).
LonLat ToRequestTerms(const MissionWorld& world, const Vec2& local);

}  // namespace zermelo::core
