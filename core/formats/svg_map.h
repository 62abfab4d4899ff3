// SVG map of a Plan over the current field: what a pilot looks at before reading the numbers.
//
// The drawing is in pixels with north up: the planar frame's x maps to SVG x and its y to minus
// SVG y, at one scale for both axes, so angles and distances on the map are true. Elements that
// tests and tools may look for carry ids: the map's frame rect "frame" (its x, y, width and
// height are the drawn area, so a point maps back as area.min.x + (px - x) / width * area width
// and area.max.y - (py - y) / height * area height), the route polyline "route", the markers
// "start" and "goal", the dashed line "straight", the land rects in group "land", the keep-out
// zones as the paths of group "keep-out" (one per zone, its name the <title>), the current
// arrows as the paths of group "currents" (each "Mx y Lx y..." from tail to tip, with the current)
// and the time since departure beside the goal and some waypoints as the texts of group "times".
// Routes overlaid on the plan's (a comparison of models) are the polylines of group "overlaid"
// ("route-1", "route-2", ..., each with its label as <title>), in colours of their own, listed
// with the plan's route in the legend's group "routes" (a row each: colour, label, ETA).
// Pure function of its inputs; safe to call from many threads at once.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/common/status.h"
#include "core/common/vec2.h"
#include "core/field/current_field.h"
#include "core/geo/local_frame.h"
#include "core/graph/obstacles.h"
#include "core/plan/plan.h"
#include "core/zones/keep_out_zone.h"

namespace zermelo::core {

struct SvgMapOptions {
  int width_px = 960;      // the drawing's width; the height follows the area's aspect ratio
  int arrows_across = 32;  // current arrows along the longer side
  int land_cell_px = 2;    // land is sampled on squares of this side (smaller: finer coast)
  std::string title;       // optional; XML-escaped
  // 320..8000 px, 2..200 arrows, 1..64 px: INVALID_ARGUMENT naming the field otherwise.
  Status Validate() const;
};

// A route drawn over the plan's, in the plan's planar frame.
struct OverlaidRoute {
  const Plan* plan = nullptr;  // at least 2 waypoints
  std::string label;           // its legend row, e.g. the forecast it was planned through
};

struct SvgMapInput {
  const Plan* plan = nullptr;
  const CurrentField* field = nullptr;  // sampled at (local point, depth_m, time)
  double depth_m = 0.0;
  const ObstacleMap* land = nullptr;                   // optional; drawn where PointBlocked
  const std::vector<KeepOutZone>* keep_out = nullptr;  // optional; planar, drawn as outlines
  const LocalFrame* frame = nullptr;  // for lon/lat graticule labels; null for analytic fields
  // In the planar frame. Default: the plan's bounding box with a margin, widened so that neither
  // side is below 0.4 of the other, then clipped to field->Domain().
  std::optional<Box> area;
  std::optional<double> time;  // when the current is drawn; default: plan->depart_time
  // Other routes over the plan's, at most kMaxOverlaidRoutes; with any, `plan_label` names the
  // plan's row in the legend, and the default area holds every route.
  std::vector<OverlaidRoute> overlaid;
  std::string plan_label;
  // Optional: one line under the ETA in the legend, in group "eta-spread" (the ETA spread,
  // core/spread/spread_text.h); XML-escaped.
  std::string eta_spread;
};

inline constexpr std::size_t kMaxOverlaidRoutes = 7;

// A standalone SVG 1.1 document: land, current arrows coloured and scaled by speed with a speed
// scale, the route with waypoint markers and elapsed times, start and goal markers, the straight
// start-goal line dashed, a scale bar, lon/lat graticule labels when `frame` is given (x/y ticks
// otherwise), and a legend with the departure, the ETA (RFC 3339 when geographic), the travel time
// and the straight-line distance. INVALID_ARGUMENT for bad options, a null plan or field, a plan of
// fewer than two waypoints, non-finite inputs or an empty area.
Result<std::string> RenderSvgMap(const SvgMapInput& input, const SvgMapOptions& options);

}  // namespace zermelo::core
