#include "core/mission/mission_world.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <span>
#include <string>
#include <utility>

#include "core/common/format.h"
#include "core/common/safe_text.h"
#include "core/field/grid_locator.h"
#include "core/field/hold_last_field.h"
#include "core/field/land_obstacles.h"
#include "core/forecast/bathymetry_floor.h"

namespace zermelo::core {
namespace {

// Margin around a leg's (or the mission's) box: half the longest leg, and at least this many
// metres, so that a route can swing wide of the straight line (into a favourable current, round
// land).
constexpr double kMinMarginM = 20e3;

Box Widened(const Box& box, double margin) {
  return {box.min - Vec2::Constant(margin), box.max + Vec2::Constant(margin)};
}

Box BoundingBox(const Vec2& start, const std::vector<Vec2>& goals) {
  Box box{start, start};
  for (const Vec2& g : goals) {
    box.min = box.min.cwiseMin(g);
    box.max = box.max.cwiseMax(g);
  }
  return box;
}

double LongestLeg(const Vec2& start, const std::vector<Vec2>& goals) {
  double longest = 0.0;
  Vec2 from = start;
  for (const Vec2& g : goals) {
    longest = std::max(longest, (g - from).norm());
    from = g;
  }
  return longest;
}

std::string PointName(std::size_t index) {
  return index == 0 ? "start" : "goals[" + std::to_string(index - 1) + "]";
}

std::string FormatPoint(const Vec2& p) {
  return "(" + FormatNumber(p.x()) + ", " + FormatNumber(p.y()) + ")";
}

Status CheckFinite(const MissionRequest& request) {
  if (request.goals.empty()) return InvalidArgument("goals: needs at least one goal");
  for (std::size_t k = 0; k <= request.goals.size(); ++k) {
    const Vec2& p = k == 0 ? request.start : request.goals[k - 1];
    if (!p.allFinite()) return InvalidArgument(PointName(k) + ": must be finite numbers");
  }
  return OkStatus();
}

Status CheckGeographic(const MissionRequest& request) {
  for (std::size_t k = 0; k <= request.goals.size(); ++k) {
    const Vec2& p = k == 0 ? request.start : request.goals[k - 1];
    if (!(p.y() > -90.0 && p.y() < 90.0) || std::abs(p.x()) > 360.0) {
      return InvalidArgument(
          PointName(k) + ": latitude must be inside (-90, 90) and longitude within +-360 (got " +
          FormatPoint(p) + ")");
    }
  }
  return OkStatus();
}

// The frame's centre: the middle of the box of the mission's points, longitudes taken relative to
// the start so that a mission across the antimeridian stays together.
LonLat MissionCentre(const MissionRequest& request) {
  const double lon0 = request.start.x();
  double lon_min = 0.0;
  double lon_max = 0.0;
  double lat_min = request.start.y();
  double lat_max = request.start.y();
  for (const Vec2& g : request.goals) {
    const double dlon = std::remainder(g.x() - lon0, 360.0);
    lon_min = std::min(lon_min, dlon);
    lon_max = std::max(lon_max, dlon);
    lat_min = std::min(lat_min, g.y());
    lat_max = std::max(lat_max, g.y());
  }
  return {std::remainder(lon0 + 0.5 * (lon_min + lon_max), 360.0), 0.5 * (lat_min + lat_max)};
}

Result<ForecastGrid> BandAveraged(const MissionRequest& request, const ForecastSource& source,
                                  const std::optional<ResampledFloor>& file_floor) {
  if (!request.dive) return source.grid;
  Result<ForecastGrid> averaged = AverageOverDiveBand(
      source.grid, *request.dive,
      file_floor ? std::span<const float>(file_floor->depth_m) : std::span<const float>());
  if (!averaged.ok()) return InvalidArgument("dive: " + averaged.status().message());
  return averaged;
}

// The request's keep-out zones in the world's frame, joined to its land as `obstacles`; a start
// or goal inside a zone is refused naming the zone.
Status AddKeepOut(const MissionRequest& request, const MissionGeometry& geometry,
                  MissionWorld& world) {
  world.land = world.obstacles;
  if (request.keep_out.empty()) return OkStatus();
  if (CountZoneVertices(request.keep_out) > kMaxKeepOutVertices) {
    return InvalidArgument("keep_out: " + std::to_string(CountZoneVertices(request.keep_out)) +
                           " positions, above the limit of " + std::to_string(kMaxKeepOutVertices));
  }
  std::vector<KeepOutZone> planar = request.keep_out;
  if (world.frame) {
    Result<std::vector<KeepOutZone>> projected = ToPlanarZones(request.keep_out, *world.frame);
    if (!projected.ok()) return projected.status();
    planar = std::move(projected).value();
  }
  auto zones = std::make_shared<const ZoneObstacles>(std::move(planar));
  for (std::size_t k = 0; k <= geometry.goals.size(); ++k) {
    const Vec2& local = k == 0 ? geometry.start : geometry.goals[k - 1];
    const Vec2& asked = k == 0 ? request.start : request.goals[k - 1];
    if (const std::optional<std::size_t> zone = zones->ZoneAt(local)) {
      return InvalidArgument(PointName(k) + ": " + FormatPoint(asked) +
                             " is inside the keep-out zone " +
                             QuoteText(zones->zones()[*zone].name));
    }
  }
  world.keep_out = zones;
  world.obstacles = std::make_shared<const UnionObstacles>(world.land, zones);
  return OkStatus();
}

// Where the dive band meets the sea floor in the mission's area: the glider turns early there
// (dive_profile.h), which the pilot should know.
void AddFloorWarning(const DiveProfile& dive, const NavigableWater& floors, MissionWorld& world) {
  const double bottom = dive.dive_to_m;
  const NavigableWater::FloorCount count = floors.CountShallowerThan(bottom);
  if (count.shallower == 0) return;
  world.warnings.push_back(
      "the dive to " + FormatNumber(bottom) + " m meets the sea floor in " +
      std::to_string(count.shallower) + " of " + std::to_string(count.water) +
      " water cells of the mission's area (the shallowest " +
      FormatNumber(std::round(count.shallowest_m)) + " m" +
      (count.bathymetry
           ? ", by " + floors.FloorSource() + "): there the glider turns " +
                 FormatNumber(dive.floor_margin_m) + " m above the floor (dive.floor_margin_m)"
           : ", its deepest water level): there the glider turns at that level"));
}

Result<MissionGeometry> ForecastGeometry(const MissionRequest& request,
                                         const ForecastSource& source) {
  if (Status s = CheckGeographic(request); !s.ok()) return s;
  if (request.dive) {
    if (Status s = request.dive->Validate(); !s.ok()) {
      return InvalidArgument("dive: " + s.message());
    }
  }
  // A separate bathymetry replaces the forecast's floor before the dive band is averaged (the
  // glider turns at that floor) and in the water limits.
  std::optional<ResampledFloor> file_floor;
  if (request.bathymetry) {
    file_floor = std::visit(
        [&](const auto& data) { return ResampleFloor(*request.bathymetry, *data); }, source.grid);
  }
  Result<ForecastGrid> grid = BandAveraged(request, source, file_floor);
  if (!grid.ok()) return grid.status();

  auto world = std::make_shared<MissionWorld>();
  world->name = source.name;
  std::visit(
      [&](const auto& data) {
        world->reference = data->reference;
        world->file = data->file;
      },
      source.grid);
  world->frame.emplace(MissionCentre(request));
  MissionGeometry geometry;
  geometry.geographic = true;
  geometry.start = world->frame->ToLocal({request.start.x(), request.start.y()});
  for (const Vec2& g : request.goals) {
    geometry.goals.push_back(world->frame->ToLocal({g.x(), g.y()}));
  }
  world->area = Widened(BoundingBox(geometry.start, geometry.goals),
                        std::max(0.5 * LongestLeg(geometry.start, geometry.goals), kMinMarginM));

  Result<GriddedCurrentField> field = std::visit(
      [&](const auto& data) {
        return GriddedCurrentField::Create(data, *world->frame, source.interpolation, world->area);
      },
      *grid);
  if (!field.ok() && field.status().message().find(kNoOverlapReason) != std::string::npos) {
    // The area holds every point of the mission, so none of them is on the grid: name the first,
    // as a point outside the grid is named below.
    return OutOfRange(PointName(0) + ": " + FormatPoint(request.start) +
                      " is outside the forecast area of " + source.name +
                      ", as are all the mission's points (its area " +
                      std::string(kNoOverlapReason) + ")");
  }
  if (!field.ok()) return field.status();
  auto gridded = std::make_shared<const GriddedCurrentField>(std::move(field).value());
  world->gridded = gridded;
  // Surface flight samples the top level; a dive band has been averaged into one level.
  world->depth_m = gridded->depths_m().front();
  std::shared_ptr<const NavigableWater> limits;
  if (request.water.Any() || request.dive || file_floor) {
    Result<NavigableWater> water = std::visit(
        [&](const auto& data) {
          return NavigableWater::Build(*data, *gridded, request.water,
                                       file_floor ? &*file_floor : nullptr);
        },
        source.grid);
    if (!water.ok()) return water.status();
    limits = std::make_shared<const NavigableWater>(std::move(water).value());
    if (file_floor) {
      world->warnings.push_back(
          "the sea floor is " + file_floor->source +
          " (the shallowest of its values in each forecast cell), not the forecast's own " +
          "bathymetry or levels, for min_depth_m and the dive band");
    }
    if (request.dive) AddFloorWarning(*request.dive, *limits, *world);
  }
  if (request.water.Any()) {
    world->bare_land = std::make_shared<const LandObstacles>(*gridded, world->depth_m);
    world->water_limits = limits;
  } else {
    limits = nullptr;  // floors only, for the warning: nothing to refuse
  }
  const auto land = std::make_shared<const LandObstacles>(*gridded, world->depth_m, limits);
  world->obstacles = land;
  world->forecast_span = gridded->Span();
  if (request.dive && request.dive->dive_to_m > DepthLevels(source.grid).back()) {
    const double deepest = DepthLevels(source.grid).back();
    world->warnings.push_back("the dive to " + FormatNumber(request.dive->dive_to_m) +
                              " m goes below the deepest level of " + source.name + " (" +
                              FormatNumber(deepest) +
                              " m): where the water is deeper, the currents "
                              "below " +
                              FormatNumber(deepest) + " m are held at that level's values");
  }
  if (request.beyond_forecast == BeyondForecast::kHoldLast) {
    world->field = std::make_shared<const HoldLastField>(gridded);
  } else {
    world->field = gridded;
  }

  for (std::size_t k = 0; k <= geometry.goals.size(); ++k) {
    const Vec2& local = k == 0 ? geometry.start : geometry.goals[k - 1];
    const Vec2& asked = k == 0 ? request.start : request.goals[k - 1];
    double fx = 0.0;
    double fy = 0.0;
    if (!gridded->LocateIndex(local, fx, fy)) {
      return OutOfRange(PointName(k) + ": " + FormatPoint(asked) +
                        " is outside the forecast area of " + source.name);
    }
    if (world->obstacles->PointBlocked(local)) {
      const std::string why = land->LimitReason(local);
      return InvalidArgument(PointName(k) + ": " + FormatPoint(asked) +
                             (why.empty() ? " is on land in " + source.name
                                          : " is refused by the mission's water limits: " + why));
    }
  }
  if (Status s = AddKeepOut(request, geometry, *world); !s.ok()) return s;
  geometry.world = std::move(world);
  return geometry;
}

Result<MissionGeometry> AnalyticGeometry(const MissionRequest& request,
                                         const AnalyticSource& source) {
  if (!source.field) return InvalidArgument("source: the analytic field is missing");
  if (request.dive) return InvalidArgument("dive: an analytic field has no depth");
  if (request.water.min_depth_m != 0.0) {
    return InvalidArgument("min_depth_m: " + source.name +
                           " is an analytic field, with no sea floor");
  }
  if (request.water.coast_margin_m != 0.0) {
    return InvalidArgument("coast_margin_m: " + source.name +
                           " is an analytic field, with no coast");
  }
  if (request.bathymetry) {
    return InvalidArgument("bathymetry: " + source.name +
                           " is an analytic field, with no sea floor");
  }
  if (request.beyond_forecast == BeyondForecast::kHoldLast) {
    return InvalidArgument("beyond_forecast: " + source.name + " is not a forecast");
  }
  auto world = std::make_shared<MissionWorld>();
  world->name = source.name;
  world->field = source.field;
  world->obstacles = source.obstacles;
  world->forecast_span = source.field->Span();
  world->area = source.field->Domain();
  MissionGeometry geometry;
  geometry.start = request.start;
  geometry.goals = request.goals;
  for (std::size_t k = 0; k <= geometry.goals.size(); ++k) {
    const Vec2& p = k == 0 ? geometry.start : geometry.goals[k - 1];
    const Box d = world->area;
    if (!d.Contains(p)) {
      return InvalidArgument(PointName(k) + ": " + FormatPoint(p) +
                             " is outside the field's domain [" + FormatNumber(d.min.x()) + ", " +
                             FormatNumber(d.max.x()) + "] x [" + FormatNumber(d.min.y()) + ", " +
                             FormatNumber(d.max.y()) + "]");
    }
    if (world->obstacles && world->obstacles->PointBlocked(p)) {
      return InvalidArgument(PointName(k) + ": " + FormatPoint(p) + " is on an obstacle");
    }
  }
  if (Status s = AddKeepOut(request, geometry, *world); !s.ok()) return s;
  geometry.world = std::move(world);
  return geometry;
}

}  // namespace

Result<MissionGeometry> BuildMissionGeometry(const MissionRequest& request) {
  if (Status s = CheckFinite(request); !s.ok()) return s;
  return std::visit(
      [&](const auto& source) -> Result<MissionGeometry> {
        using Source = std::decay_t<decltype(source)>;
        if constexpr (std::is_same_v<Source, ForecastSource>) {
          return ForecastGeometry(request, source);
        } else {
          return AnalyticGeometry(request, source);
        }
      },
      request.source);
}

Result<GridGraph> BuildLegGraph(const MissionGeometry& geometry, const Vec2& from, const Vec2& to,
                                double spacing, int sectors, double max_vertices) {
  const Box domain = geometry.world->field->Domain();
  Box box = domain;
  if (geometry.geographic) {
    box = Widened(Box{from.cwiseMin(to), from.cwiseMax(to)},
                  std::max(0.5 * (to - from).norm(), kMinMarginM));
    box.min = box.min.cwiseMax(domain.min);
    box.max = box.max.cwiseMin(domain.max);
  }
  const Vec2 size = box.max - box.min;
  const double vertices = (size.x() / spacing + 1.0) * (size.y() / spacing + 1.0);
  if (vertices > max_vertices) {
    return InvalidArgument("grid_spacing: " + FormatNumber(spacing) + " gives " +
                           FormatNumber(vertices) + " vertices over a leg's area; the limit is " +
                           FormatNumber(max_vertices));
  }
  Result<GridGraph> graph = GridGraph::Create(box, spacing, sectors);
  if (!graph.ok()) return InvalidArgument("grid_spacing: " + graph.status().message());
  for (const Vec2& p : {from, to}) {
    if (!graph->Bounds().Contains(p)) {
      return InvalidArgument("grid_spacing: " + FormatPoint(p) +
                             " lies beyond the last grid vertex; use a spacing that fits");
    }
  }
  return graph;
}

LonLat ToRequestTerms(const MissionWorld& world, const Vec2& local) {
  if (world.frame) return world.frame->ToGeographic(local);
  return {local.x(), local.y()};
}

}  // namespace zermelo::core
