// The mission API: one call from a mission request in geographic terms to a plan a glider can fly.
//
// PlanMission() is what zermelo-plan and the planning service both call. A request names its
// field (a loaded forecast, or an analytic field in its own frame), a start and one or more goals
// visited in order, a departure time or a window to search, the glider (speed through the water,
// dive profile) and the planner (grid, sectors, method, smoothing, refinement, corridor). The
// pipeline for each leg: a TVE-family graph search (in a corridor around a coarse search when
// asked), the paper's smoothing, then optionally the refinement toward the true optimum; each leg
// leaves at the arrival time of the one before. With a departure window it first finds the best
// departure (core/departure/departure_search.h) with every sample a full multi-leg search run on
// the caller's thread pool, then plans that departure.
//
// Errors: INVALID_ARGUMENT naming the request field ("goals[1]: (-124.2, 48.3) is on land in
// wa_RTOFS_global.nc", "speed: must be positive (got 0)", "goals[0]: the same point as the
// start", "start: (14, 67.5) is inside the keep-out zone 'lane'"); OUT_OF_RANGE for a time outside
// the forecast; CANCELLED / DEADLINE_EXCEEDED when `stop` fires before anything usable. A route
// that does not exist is not an error but an outcome (kUnreachable, with the reason); nor is a stop
// after a route exists (kApproximate, keeping it). Thread-safe: the
// request's field is only read, so many missions may run at once over one loaded forecast.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/common/status.h"
#include "core/common/stop_condition.h"
#include "core/common/termination.h"
#include "core/common/thread_pool.h"
#include "core/departure/departure_search.h"
#include "core/field/current_field.h"
#include "core/field/gridded_field.h"
#include "core/field/navigable_water.h"
#include "core/forecast/bathymetry.h"
#include "core/forecast/dive_profile.h"
#include "core/forecast/load_forecast.h"
#include "core/geo/local_frame.h"
#include "core/graph/obstacles.h"
#include "core/mission/mission_defaults.h"
#include "core/plan/plan.h"
#include "core/route/refinement.h"
#include "core/search/search.h"
#include "core/spread/eta_spread.h"
#include "core/zones/keep_out_geojson.h"
#include "core/zones/zone_obstacles.h"

namespace zermelo::core {

// A loaded forecast. Missions over it are geographic: points are (lon_deg, lat_deg), times are
// seconds since the Unix epoch, speeds m/s, distances metres.
struct ForecastSource {
  std::string name;  // the forecast's id or file name, as errors and plans name it
  ForecastGrid grid;
  InterpolationOptions interpolation;
};

// An analytic field in its own planar frame and units (the meandering jet of DESIGN.md).
struct AnalyticSource {
  std::string name;  // "jet"
  std::shared_ptr<const CurrentField> field;
  std::shared_ptr<const ObstacleMap> obstacles;  // optional
};

using MissionSource = std::variant<ForecastSource, AnalyticSource>;

// Times of an analytic field are bounded where a double still resolves a plan: at |t| <= 1e6 the
// spacing of doubles is 1.2e-10, 1e-11 of the jet's travel times; at 1e16 it is 2, and a travel
// time of 8.5 rounds away.
inline constexpr double kMaxAnalyticTime = 1e6;
// Speed through the water over a forecast, m/s: ocean gliders fly 0.2 to 0.5, propeller AUVs up
// to 2 or 3; a higher figure is a unit mistake (knots, km/h, cm/s), not a vehicle.
inline constexpr double kMaxForecastSpeedMps = 5.0;

struct DepartureWindow {
  double begin = 0.0;           // earliest departure, in the field's time
  double end = 0.0;             // latest departure, >= begin
  double step = 0.0;            // spacing of the sampled departures, > 0
  double time_tolerance = 0.0;  // Brent's tolerance on the departure; 0 = step / 100
  // Grid spacing of the sampling searches (the paper's coarser graph); 0 = the plan's own grid.
  double sample_grid_spacing = 0.0;
};

// What happens when a route runs past the end of the forecast.
enum class BeyondForecast {
  kFail,      // such a route does not exist: the mission is unreachable, saying so
  kHoldLast,  // the last step's currents hold from its time on; the plan warns from when
};
std::string_view BeyondForecastName(BeyondForecast beyond);
std::optional<BeyondForecast> ParseBeyondForecast(std::string_view name);  // "fail", "hold-last"

struct MissionRequest {
  MissionSource source;
  Vec2 start = Vec2::Zero();  // (lon_deg, lat_deg) for a forecast, (x, y) for an analytic field
  std::vector<Vec2> goals;    // visited in order; at least one
  std::optional<double> depart_time;  // default: the field's first time (0 for analytic)
  std::optional<DepartureWindow> departure_window;  // instead of depart_time: find the best one
  double speed = kForecastDefaults.speed;  // through the water, m/s (field units for analytic)
  std::optional<DiveProfile> dive;         // forecasts only; none: the glider flies at the surface
  double grid_spacing = kForecastDefaults.grid_spacing;  // m (field units for analytic)
  int sectors = 3;
  SearchOptions search;  // the method and its pruning
  // Relative tolerance of every edge's time integration, in [kMinRelativeTolerance, 0.1).
  double tolerance = 1e-5;
  bool smooth = true;
  bool refine = false;
  RefinementOptions refinement;
  std::optional<double> corridor_width;  // m (field units): the corridor search's half-width
  double corridor_coarse_spacing = 0.0;  // 0 = 4 x grid_spacing
  BeyondForecast beyond_forecast = BeyondForecast::kFail;
  double max_vertices = 4.0e6;  // per leg graph: a limit on memory and time
  // Areas no leg may enter, in the request's terms like `start` (core/zones/keep_out_zone.h). A
  // start or goal in one is INVALID_ARGUMENT naming it; a goal they cut off is kUnreachable,
  // the reason naming the zones the route would cross without them.
  std::vector<KeepOutZone> keep_out;
  // Forecasts only: water shallower than min_depth_m or nearer land than coast_margin_m is
  // refused like land (core/field/navigable_water.h). A start or goal there is INVALID_ARGUMENT
  // saying why; a goal the limits cut off is kUnreachable, the reason naming them.
  WaterLimits water;
  // Forecasts only: a separate bathymetry file (core/forecast/bathymetry.h), resampled onto the
  // forecast's nodes (the shallowest value in each node's cell: bathymetry_floor.h). Where it has
  // a value it takes precedence over the forecast's own sea floor, for the water limits and the
  // dive band's turn at the floor; the plan's warnings say so. It must cover every water node of
  // the mission's area, else INVALID_ARGUMENT naming `bathymetry`.
  std::shared_ptr<const Bathymetry> bathymetry;
  // Monte Carlo re-flights of the plan's route (core/spread/eta_spread.h): not run by
  // PlanMission but after it, by AddEtaSpread (core/mission/mission_spread.h).
  std::optional<EtaSpreadOptions> eta_spread;
};

// OMPL's PlannerStatus in this planner's words. kReached is OMPL's EXACT (every stage asked for
// ran to its end), kApproximate a StopCondition that fired during smoothing, refinement or a
// departure search after a route existed (the plan is that route, re-flown to the last goal;
// plan.stats.termination says why and where), kUnreachable OMPL's INFEASIBLE. A stop before
// any route exists is no outcome but CANCELLED / DEADLINE_EXCEEDED.
enum class MissionOutcome { kReached, kApproximate, kUnreachable };
// "reached", "approximate", "unreachable": the one spelling (the proto's OUTCOME_ names agree).
std::string_view MissionOutcomeName(MissionOutcome outcome);

// The pieces a plan was flown through, kept for exports that draw it (the SVG map).
struct MissionWorld {
  std::optional<LocalFrame> frame;            // set for forecasts
  std::shared_ptr<const CurrentField> field;  // as planned through (held past its end if asked)
  // What planning avoids: `land` and `keep_out` together.
  std::shared_ptr<const ObstacleMap> obstacles;
  std::shared_ptr<const ObstacleMap> land;       // land (within the water limits), or the analytic
                                                 // source's obstacles
  std::shared_ptr<const ObstacleMap> bare_land;  // land alone; set only with water limits
  std::shared_ptr<const NavigableWater> water_limits;  // set only with water limits
  std::shared_ptr<const ZoneObstacles> keep_out;       // in the planar frame; null without zones
  std::shared_ptr<const GriddedCurrentField> gridded;  // forecasts only
  double depth_m = 0.0;                                // the level the currents are taken at
  std::string name;
  // The forecast's cycle and the file version planned over (unknown for analytic fields).
  ReferenceTime reference;
  std::optional<FileIdentity> file;
  TimeWindow forecast_span;  // the field's own span, before any holding
  Box area;                  // where the field is built (local frame)
  // What the plan must say about the field itself (a dive below the forecast's deepest level).
  std::vector<std::string> warnings;
};

struct MissionResult {
  MissionOutcome outcome = MissionOutcome::kUnreachable;
  std::string reason;  // why unreachable, or why approximate; empty when reached
  Plan plan;           // waypoints empty when unreachable
  std::optional<DepartureResult> departure;  // with a departure window
  std::shared_ptr<const MissionWorld> world;
  std::optional<EtaSpread> eta_spread;  // set by AddEtaSpread when the request asks for one
};

struct MissionProgress {
  MissionStage stage = MissionStage::kPreparing;
  double fraction = 0.0;  // of the whole mission, in [0, 1]
  std::uint64_t settled_vertices = 0;
  double elapsed_s = 0.0;
  std::string detail;  // "leg 2 of 3", "departure 2024-10-29T06:00:00Z: 81.2 h"
  // Set on kDeparture reports: the departure just evaluated (a window sample, or one of Brent's).
  std::optional<DepartureProgress> departure;
};
// Called from the thread that runs PlanMission or from the pool's threads, never concurrently.
using MissionProgressCallback = std::function<void(const MissionProgress&)>;

// `pool` runs the departure samples (the calling thread works too); null runs them in turn.
Result<MissionResult> PlanMission(const MissionRequest& request, ThreadPool* pool = nullptr,
                                  const MissionProgressCallback& progress = {},
                                  const StopCondition& stop = {});

}  // namespace zermelo::core
