#include "core/mission/mission.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <numbers>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include <Eigen/LU>

#include "core/common/format.h"
#include "core/common/utc_time.h"
#include "core/field/hold_last_field.h"
#include "core/mission/kept_route.h"
#include "core/mission/mission_world.h"
#include "core/route/leg_flight.h"
#include "core/route/smoothing.h"
#include "core/search/corridor_search.h"

namespace zermelo::core {
namespace {

using Clock = std::chrono::steady_clock;

std::string Positive(std::string_view field, double value) {
  return std::string(field) + ": must be positive (got " + FormatNumber(value) + ")";
}

Status WithinAnalyticTime(double t, std::string_view field) {
  if (std::abs(t) <= kMaxAnalyticTime) return OkStatus();
  return InvalidArgument(
      std::string(field) + ": must be within +-" + FormatNumber(kMaxAnalyticTime) +
      " for an analytic field, where double precision holds (got " + FormatNumber(t) + ")");
}

Status CheckAnalyticTimes(const MissionRequest& r) {
  if (r.depart_time) {
    if (Status s = WithinAnalyticTime(*r.depart_time, "depart_time"); !s.ok()) return s;
  }
  if (const auto& w = r.departure_window) {
    if (Status s = WithinAnalyticTime(w->begin, "departure_window.begin"); !s.ok()) return s;
    if (Status s = WithinAnalyticTime(w->end, "departure_window.end"); !s.ok()) return s;
  }
  return OkStatus();
}

// A goal where the glider already is leaves nothing to plan: most likely a wrong goto list.
Status CheckGoalsMove(const MissionRequest& r) {
  for (std::size_t k = 0; k < r.goals.size(); ++k) {
    const Vec2& before = k == 0 ? r.start : r.goals[k - 1];
    if (r.goals[k] == before) {
      return InvalidArgument(
          "goals[" + std::to_string(k) + "]: the same point as " +
          (k == 0 ? std::string("the start") : "goals[" + std::to_string(k - 1) + "]") +
          " (nothing to plan)");
    }
  }
  return OkStatus();
}

Status ValidateScalars(const MissionRequest& r) {
  if (!(r.speed > 0.0) || !std::isfinite(r.speed)) {
    return InvalidArgument(Positive("speed", r.speed));
  }
  if (!(r.grid_spacing > 0.0) || !std::isfinite(r.grid_spacing)) {
    return InvalidArgument(Positive("grid_spacing", r.grid_spacing));
  }
  if (r.sectors < 1 || r.sectors > 8) {
    return InvalidArgument("sectors: must be between 1 and 8 (got " + std::to_string(r.sectors) +
                           ")");
  }
  if (std::holds_alternative<ForecastSource>(r.source) && r.speed > kMaxForecastSpeedMps) {
    return InvalidArgument("speed: at most " + FormatNumber(kMaxForecastSpeedMps) +
                           " m/s through the water (got " + FormatNumber(r.speed) + ")");
  }
  if (!(r.tolerance >= kMinRelativeTolerance) || !(r.tolerance < 0.1)) {
    return InvalidArgument("tolerance: must be within [" + FormatNumber(kMinRelativeTolerance) +
                           ", 0.1): tighter than that a double cannot tell (got " +
                           FormatNumber(r.tolerance) + ")");
  }
  if (Status s = r.search.Validate(); !s.ok()) return InvalidArgument("search: " + s.message());
  if (r.refine) {
    if (Status s = r.refinement.Validate(); !s.ok()) {
      return InvalidArgument("refinement: " + s.message());
    }
  }
  if (r.corridor_width && (!(*r.corridor_width > 0.0) || !std::isfinite(*r.corridor_width))) {
    return InvalidArgument(Positive("corridor_width", *r.corridor_width));
  }
  if (!(r.corridor_coarse_spacing >= 0.0) || !std::isfinite(r.corridor_coarse_spacing)) {
    return InvalidArgument("corridor_coarse_spacing: must be 0 (automatic) or positive (got " +
                           FormatNumber(r.corridor_coarse_spacing) + ")");
  }
  if (!(r.max_vertices > 0.0)) return InvalidArgument(Positive("max_vertices", r.max_vertices));
  if (r.depart_time && r.departure_window) {
    return InvalidArgument("departure_window: give either a departure time or a window, not both");
  }
  if (r.depart_time && !std::isfinite(*r.depart_time)) {
    return InvalidArgument("depart_time: must be a finite time");
  }
  if (const auto& w = r.departure_window) {
    if (!std::isfinite(w->begin) || !std::isfinite(w->end) || !(w->end >= w->begin)) {
      return InvalidArgument("departure_window: needs finite begin <= end (got " +
                             FormatNumber(w->begin) + " to " + FormatNumber(w->end) + ")");
    }
    if (!(w->step > 0.0) || !std::isfinite(w->step)) {
      return InvalidArgument(Positive("departure_window.step", w->step));
    }
    if (!(w->time_tolerance >= 0.0) || !(w->sample_grid_spacing >= 0.0)) {
      return InvalidArgument(
          "departure_window: time_tolerance and sample_grid_spacing must be 0 or positive");
    }
  }
  if (std::holds_alternative<AnalyticSource>(r.source)) {
    if (Status s = CheckAnalyticTimes(r); !s.ok()) return s;
  }
  return CheckGoalsMove(r);
}

// Serialises progress reports from the mission's thread and the pool's.
class ProgressReporter {
 public:
  explicit ProgressReporter(const MissionProgressCallback& callback)
      : callback_(callback), started_(Clock::now()) {}

  void Report(MissionStage stage, double fraction, std::uint64_t settled, std::string detail,
              std::optional<DepartureProgress> departure = std::nullopt) {
    if (!callback_) return;
    const std::lock_guard lock(mutex_);
    settled_ += settled;
    callback_({stage, fraction, settled_,
               std::chrono::duration<double>(Clock::now() - started_).count(), std::move(detail),
               std::move(departure)});
  }
  // A report from inside a search: `settled` so far in it, on top of those reported before; at
  // most one per kLiveInterval so that a fast search does not flood the callback.
  void ReportLive(MissionStage stage, double fraction, std::uint64_t settled,
                  const std::string& detail) {
    if (!callback_) return;
    const std::lock_guard lock(mutex_);
    const auto now = Clock::now();
    if (now - last_live_ < kLiveInterval) return;
    last_live_ = now;
    callback_({stage, fraction, settled_ + settled,
               std::chrono::duration<double>(now - started_).count(), detail, std::nullopt});
  }
  void AddSettled(std::uint64_t settled) {
    const std::lock_guard lock(mutex_);
    settled_ += settled;
  }

 private:
  const MissionProgressCallback& callback_;
  Clock::time_point started_;
  static constexpr std::chrono::milliseconds kLiveInterval{100};
  std::mutex mutex_;
  std::uint64_t settled_ = 0;
  Clock::time_point last_live_;
};

// A mission being planned: its geometry and request, and how times read in messages.
class MissionRun {
 public:
  MissionRun(const MissionRequest& request, MissionGeometry geometry, ProgressReporter& progress,
             const StopCondition& stop)
      : request_(request), geometry_(std::move(geometry)), progress_(progress), stop_(stop) {
    cost_.speed = request.speed;
    cost_.relative_tolerance = request.tolerance;
  }

  const MissionWorld& world() const { return *geometry_.world; }
  std::string FormatTime(double t) const {
    return geometry_.geographic ? FormatRfc3339(t) : FormatNumber(t);
  }

  // Graph searches only, leg after leg: the mission's travel time for a departure, as the
  // departure search samples it.
  Result<DepartureEvaluation> EvaluateDeparture(double depart, double spacing,
                                                const StopCondition& stop) const;
  // The whole pipeline from `depart`: the plan, or why there is none. A stop during smoothing or
  // refinement of the last leg keeps the route so far (kApproximate); a stop before that, with
  // no route to the last goal yet, is CANCELLED / DEADLINE_EXCEEDED.
  Result<MissionResult> PlanFrom(double depart);
  // The kept graph route of an evaluated departure, re-flown, as an approximate plan: the departure
  // search (or the final plan's search) was cut short in `stage`. Nothing when none was kept.
  std::optional<Result<MissionResult>> PlanKept(double depart, MissionStage stage);

 private:
  struct LegSearch {
    SearchResult result;
    std::string unreachable_reason;
  };
  Result<LegSearch> SearchLeg(std::size_t leg, double depart, double spacing,
                              const StopCondition& stop,
                              std::function<void(std::uint64_t)> on_progress = {}) const;
  std::string PastForecastReason(std::size_t leg, const SearchProblem& problem) const;
  std::string KeepOutReason(std::size_t leg, const SearchProblem& problem) const;
  FlightContext Flight() const {
    return {world().field.get(), world().obstacles.get(), cost_, world().depth_m};
  }
  Status Describe(const std::vector<PathPoint>& path, const std::vector<std::size_t>& goal_index,
                  Plan& plan) const;
  MissionResult StartResult(double depart) const;
  // Travel time, legs, waypoints and warnings of a plan along `path`; the outcome from its stats.
  Status Finish(const std::vector<PathPoint>& path, const std::vector<std::size_t>& goal_index,
                MissionResult& out) const;

  const MissionRequest& request_;
  MissionGeometry geometry_;
  ProgressReporter& progress_;
  const StopCondition& stop_;
  EdgeCostOptions cost_;
  mutable KeptRoutes kept_;  // the departure evaluations' best routes
};

// CANCELLED / DEADLINE_EXCEEDED for a stop that leaves nothing usable, naming where it fired.
Status Stopped(const StopCondition& stop, const std::string& during) {
  return stop.Cancelled()
             ? Status(StatusCode::kCancelled, "cancelled during " + during)
             : Status(StatusCode::kDeadlineExceeded, "deadline exceeded during " + during);
}

std::string GoalName(std::size_t leg) {
  return "goals[" + std::to_string(leg) + "]";
}

Result<MissionRun::LegSearch> MissionRun::SearchLeg(
    std::size_t leg, double depart, double spacing, const StopCondition& stop,
    std::function<void(std::uint64_t)> on_progress) const {
  const Vec2 from = leg == 0 ? geometry_.start : geometry_.goals[leg - 1];
  const Vec2& to = geometry_.goals[leg];
  Result<GridGraph> graph =
      BuildLegGraph(geometry_, from, to, spacing, request_.sectors, request_.max_vertices);
  if (!graph.ok()) return graph.status();
  SearchProblem problem;
  problem.graph = &*graph;
  problem.field = world().field.get();
  problem.obstacles = world().obstacles.get();
  problem.start = from;
  problem.goal = to;
  problem.depart_time = depart;
  problem.depth_m = world().depth_m;
  problem.cost = cost_;
  problem.on_progress = std::move(on_progress);
  LegSearch out;
  if (request_.corridor_width) {
    CorridorOptions corridor;
    corridor.width = *request_.corridor_width;
    corridor.coarse_spacing = request_.corridor_coarse_spacing;
    Result<CorridorResult> result = CorridorSearch(problem, request_.search, corridor, stop);
    if (!result.ok()) return result.status();
    out.result = std::move(result->result);
  } else {
    Result<SearchResult> result = Search(problem, request_.search, stop);
    if (!result.ok()) return result.status();
    out.result = std::move(result).value();
  }
  if (out.result.outcome == SearchOutcome::kUnreachable) {
    out.unreachable_reason = PastForecastReason(leg, problem);
  }
  return out;
}

// Why a leg found no route: often only because every route outlasts the forecast. Searching
// again with the last step held tells, and tells when the glider would arrive.
std::string MissionRun::PastForecastReason(std::size_t leg, const SearchProblem& problem) const {
  std::string plain = "no route reaches " + GoalName(leg) + " from " +
                      (leg == 0 ? std::string("the start") : GoalName(leg - 1)) +
                      " at the glider's speed";
  if (std::string zones = KeepOutReason(leg, problem); !zones.empty()) return zones;
  const double end = world().forecast_span.end;
  if (request_.beyond_forecast == BeyondForecast::kHoldLast || !std::isfinite(end)) return plain;
  const HoldLastField held(world().field);
  SearchProblem again = problem;
  again.field = &held;
  const Result<SearchResult> result = Search(again, request_.search, stop_);
  if (!result.ok() || result->outcome != SearchOutcome::kReached) return plain;
  return "no route reaches " + GoalName(leg) + " before the forecast ends at " + FormatTime(end) +
         "; holding its last step the glider would arrive at " +
         FormatTime(problem.depart_time + result->travel_time) +
         " (beyond_forecast hold-last plans so)";
}

// Whether the keep-out zones are why: searched again with land alone, the route found says which
// zones stand in the way. Empty when zones are not the cause (or there are none).
std::string MissionRun::KeepOutReason(std::size_t leg, const SearchProblem& problem) const {
  if (!world().keep_out) return {};
  SearchProblem again = problem;
  again.obstacles = world().land.get();
  const Result<SearchResult> result = Search(again, request_.search, stop_);
  if (!result.ok() || result->outcome != SearchOutcome::kReached) return {};
  std::vector<std::size_t> crossed;
  for (std::size_t k = 1; k < result->path.size(); ++k) {
    for (std::size_t z :
         world().keep_out->ZonesTouched(result->path[k - 1].position, result->path[k].position)) {
      crossed.push_back(z);
    }
  }
  std::sort(crossed.begin(), crossed.end());
  crossed.erase(std::unique(crossed.begin(), crossed.end()), crossed.end());
  if (crossed.empty()) return {};
  return "no route reaches " + GoalName(leg) + " from " +
         (leg == 0 ? std::string("the start") : GoalName(leg - 1)) +
         " outside the keep-out zones: without them the route would cross " +
         ZoneNames(world().keep_out->zones(), crossed);
}

Result<DepartureEvaluation> MissionRun::EvaluateDeparture(double depart, double spacing,
                                                          const StopCondition& stop) const {
  double t = depart;
  KeptRoute route;
  route.depart_time = depart;
  route.spacing = spacing;
  route.path.push_back({geometry_.start, depart});
  for (std::size_t leg = 0; leg < geometry_.goals.size(); ++leg) {
    Result<LegSearch> search = SearchLeg(leg, t, spacing, stop);
    if (!search.ok()) return search.status();
    const SearchResult& found = search->result;
    route.stats.settled_vertices += found.stats.settled_vertices;
    route.stats.cost_function_calls += found.stats.cost_function_calls;
    route.stats.current_model_calls += found.stats.current_model_calls;
    route.stats.zermelo_fallback = route.stats.zermelo_fallback || found.stats.zermelo_fallback;
    ++route.searches;
    if (found.outcome == SearchOutcome::kStopped) return Stopped(stop, "a departure's search");
    if (found.outcome != SearchOutcome::kReached) {
      progress_.AddSettled(route.stats.settled_vertices);
      return DepartureEvaluation{std::nullopt, search->unreachable_reason};
    }
    route.path.insert(route.path.end(), found.path.begin() + 1, found.path.end());
    route.goal_index.push_back(route.path.size() - 1);
    t += found.travel_time;
  }
  progress_.AddSettled(route.stats.settled_vertices);
  route.travel_time = t - depart;
  kept_.Offer(route);
  return DepartureEvaluation{t - depart, ""};
}

// A direction in degrees clockwise from the planar frame's +y, as a compass direction where
// true north lies `north_rad` clockwise from +y.
double CompassDeg(double planar_deg, double north_rad) {
  const double deg = std::fmod(planar_deg - north_rad * 180.0 / std::numbers::pi, 360.0);
  return deg < 0.0 ? deg + 360.0 : deg;
}

// The angle, clockwise from the planar frame's +y, at which true north points at `p`: the
// meridian convergence of the mission's LocalFrame (zero for analytic fields).
double NorthAngle(const MissionWorld& world, const Vec2& p) {
  if (!world.frame) return 0.0;
  const GeographicWithJacobian g = world.frame->ToGeographicWithJacobian(p);
  const Eigen::Vector2d north = g.jacobian_deg_per_m.inverse() * Eigen::Vector2d(0.0, 1.0);
  return std::atan2(north.x(), north.y());
}

Status MissionRun::Describe(const std::vector<PathPoint>& path,
                            const std::vector<std::size_t>& goal_index, Plan& plan) const {
  std::vector<Vec2> points;
  points.reserve(path.size());
  for (const PathPoint& p : path) points.push_back(p.position);
  Result<std::vector<PlanLeg>> legs = DescribeLegs(points, path.front().time, Flight());
  if (!legs.ok()) return legs.status();
  plan.legs = std::move(legs).value();
  for (std::size_t k = 0; k < plan.legs.size(); ++k) {
    // Compass directions and east/north currents: turn the planar frame's axes onto true north.
    const double gamma = NorthAngle(world(), 0.5 * (points[k] + points[k + 1]));
    PlanLeg& leg = plan.legs[k];
    leg.heading_deg = CompassDeg(leg.heading_deg, gamma);
    leg.course_deg = CompassDeg(leg.course_deg, gamma);
    const double c = std::cos(gamma);
    const double s = std::sin(gamma);
    const Vec2 w = leg.mean_current;
    leg.mean_current = {c * w.x() - s * w.y(), s * w.x() + c * w.y()};
  }
  plan.waypoints.clear();
  for (const PathPoint& point : path) {
    PlanWaypoint wp;
    wp.local = point.position;
    wp.lon_lat = ToRequestTerms(world(), wp.local);
    wp.time = point.time;
    plan.waypoints.push_back(wp);
  }
  for (const std::size_t k : goal_index) plan.waypoints[k].is_goal = true;
  // The mission's own points, exactly as asked, rather than their round trip through the frame.
  const auto asked = [&](std::size_t i) {
    const Vec2& p = i == 0 ? request_.start : request_.goals[i - 1];
    return LonLat{p.x(), p.y()};
  };
  plan.waypoints.front().lon_lat = asked(0);
  for (std::size_t g = 0; g < goal_index.size(); ++g) {
    plan.waypoints[goal_index[g]].lon_lat = asked(g + 1);
  }
  return OkStatus();
}

MissionResult MissionRun::StartResult(double depart) const {
  MissionResult out;
  out.world = geometry_.world;
  Plan& plan = out.plan;
  plan.geographic = geometry_.geographic;
  plan.field = world().name;
  plan.speed = request_.speed;
  plan.depart_time = depart;
  return out;
}

Status MissionRun::Finish(const std::vector<PathPoint>& path,
                          const std::vector<std::size_t>& goal_index, MissionResult& out) const {
  Plan& plan = out.plan;
  plan.travel_time = path.back().time - plan.depart_time;
  if (Status s = Describe(path, goal_index, plan); !s.ok()) return s;
  plan.warnings.insert(plan.warnings.end(), world().warnings.begin(), world().warnings.end());
  const double end = world().forecast_span.end;
  if (request_.beyond_forecast == BeyondForecast::kHoldLast && plan.arrival_time() > end) {
    plan.warnings.push_back("the forecast ends at " + FormatTime(end) +
                            ": from then on the plan holds its last step's currents (arrival " +
                            FormatTime(plan.arrival_time()) + ")");
  }
  const bool stopped = IsStop(plan.stats.termination);
  out.outcome = stopped ? MissionOutcome::kApproximate : MissionOutcome::kReached;
  if (stopped) {
    out.reason =
        std::string(plan.stats.termination == Termination::kCancelled ? "cancelled"
                                                                      : "deadline exceeded") +
        " during " + std::string(MissionStageName(plan.stats.termination_stage)) +
        ": the route found until then, flyable but not the full pipeline's";
  }
  return OkStatus();
}

Result<MissionResult> MissionRun::PlanFrom(double depart) {
  MissionResult out = StartResult(depart);
  Plan& plan = out.plan;
  std::vector<PathPoint> path{{geometry_.start, depart}};
  std::vector<std::size_t> goal_index;
  const auto started = Clock::now();
  const std::size_t leg_count = geometry_.goals.size();
  const auto legs = static_cast<double>(leg_count);
  bool control_every_leg = request_.refine;  // the optimal-control time of every leg is known
  double control_sum = 0.0;
  PlanStats& stats = plan.stats;
  // A stop in the smoothing or refinement of a leg before the last leaves no route to the last
  // goal: the later legs are not searched.
  const auto stopped_before_last = [&](const std::string& detail) {
    return Stopped(stop_, std::string(MissionStageName(stats.termination_stage)) + " of " + detail +
                              ", before the later legs were searched");
  };
  for (std::size_t leg = 0; leg < leg_count; ++leg) {
    const std::string detail =
        "leg " + std::to_string(leg + 1) + " of " + std::to_string(leg_count);
    const double t = path.back().time;
    const double fraction = (static_cast<double>(leg) + 0.25) / legs;
    Result<LegSearch> search =
        SearchLeg(leg, t, request_.grid_spacing, stop_, [&](std::uint64_t settled) {
          progress_.ReportLive(MissionStage::kSearching, fraction, settled, detail);
        });
    if (!search.ok()) return search.status();
    const SearchResult& found = search->result;
    ++stats.searches;
    stats.cost_function_calls += found.stats.cost_function_calls;
    stats.current_model_calls += found.stats.current_model_calls;
    stats.settled_vertices += found.stats.settled_vertices;
    stats.zermelo_fallback = stats.zermelo_fallback || found.stats.zermelo_fallback;
    stats.termination_stage = MissionStage::kSearching;
    progress_.Report(MissionStage::kSearching, (static_cast<double>(leg) + 0.5) / legs,
                     found.stats.settled_vertices, detail);
    // Stopped in the graph search: no route to this goal, nothing usable.
    if (found.outcome == SearchOutcome::kStopped) return Stopped(stop_, "the search of " + detail);
    if (found.outcome == SearchOutcome::kUnreachable) {
      out.outcome = MissionOutcome::kUnreachable;
      out.reason = search->unreachable_reason;
      plan.waypoints.clear();
      return out;
    }
    stats.graph_waypoints += found.path.size() - (leg == 0 ? 0 : 1);
    stats.graph_travel_time += found.travel_time;
    std::vector<PathPoint> leg_path = found.path;
    const std::size_t shared = leg == 0 ? 0 : 1;  // a leg's start is the previous leg's goal
    if (request_.smooth) {
      stats.termination_stage = MissionStage::kSmoothing;
      progress_.Report(MissionStage::kSmoothing, (static_cast<double>(leg) + 0.6) / legs, 0,
                       detail);
      // Re-flown from the first point even when stopped at once: the graph route, flyable.
      Result<SmoothedPath> smoothed = SmoothPath(leg_path, Flight(), stop_);
      if (!smoothed.ok()) return smoothed.status();
      leg_path = std::move(smoothed->path);
      stats.smoothed_waypoints += leg_path.size() - shared;
      stats.smoothed_travel_time += leg_path.back().time - leg_path.front().time;
      stats.termination = smoothed->stats.termination;
    }
    if (request_.refine && !IsStop(stats.termination)) {
      stats.termination_stage = MissionStage::kRefining;
      progress_.Report(MissionStage::kRefining, (static_cast<double>(leg) + 0.8) / legs, 0, detail);
      Result<RefinedPath> refined = RefinePath(leg_path, Flight(), request_.refinement, stop_);
      if (!refined.ok()) return refined.status();
      leg_path = std::move(refined->path);
      stats.refined_waypoints += leg_path.size() - shared;
      stats.refined_travel_time += leg_path.back().time - leg_path.front().time;
      if (const std::optional<double>& control = refined->stats.control_travel_time) {
        control_sum += *control;
      } else {
        control_every_leg = false;
      }
      stats.refinement_control.emplace_back(ControlSeedName(refined->stats.control));
      if (refined->stats.termination != Termination::kCompleted) {
        stats.termination = refined->stats.termination;  // a stop, or the iteration cap
      }
    } else if (request_.refine) {
      control_every_leg = false;  // stopped before this leg's refinement
    }
    if (IsStop(stats.termination) && leg + 1 < leg_count) return stopped_before_last(detail);
    path.insert(path.end(), leg_path.begin() + 1, leg_path.end());
    goal_index.push_back(path.size() - 1);
  }
  if (control_every_leg) stats.optimal_control_travel_time = control_sum;
  stats.wall_s = std::chrono::duration<double>(Clock::now() - started).count();
  if (Status s = Finish(path, goal_index, out); !s.ok()) return s;
  progress_.Report(MissionStage::kSearching, 1.0, 0, "done");
  return out;
}

std::optional<Result<MissionResult>> MissionRun::PlanKept(double depart, MissionStage stage) {
  const std::optional<KeptRoute> kept = kept_.Leaving(depart);
  if (!kept) return std::nullopt;
  MissionResult out = StartResult(depart);
  PlanStats& stats = out.plan.stats;
  stats.searches = kept->searches;
  stats.cost_function_calls = kept->stats.cost_function_calls;
  stats.current_model_calls = kept->stats.current_model_calls;
  stats.settled_vertices = kept->stats.settled_vertices;
  stats.zermelo_fallback = kept->stats.zermelo_fallback;
  stats.graph_waypoints = kept->path.size();
  stats.graph_travel_time = kept->travel_time;
  stats.termination = StopTermination(stop_);
  stats.termination_stage = stage;
  // Re-flown, as every plan is: the times are the flight's, not the graph's.
  std::vector<Vec2> points;
  points.reserve(kept->path.size());
  for (const PathPoint& p : kept->path) points.push_back(p.position);
  const std::optional<std::vector<double>> times = FlyPolyline(points, depart, Flight());
  if (!times) return Result<MissionResult>(Internal("the kept departure route cannot be re-flown"));
  std::vector<PathPoint> path;
  path.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) path.push_back({points[i], (*times)[i]});
  if (Status s = Finish(path, kept->goal_index, out); !s.ok()) return Result<MissionResult>(s);
  return out;
}

Result<double> DepartureTime(const MissionRequest& request, const MissionRun& run) {
  const TimeWindow span = run.world().forecast_span;
  // A forecast starts at its first step; an analytic field at its time 0 when it has one.
  const double fallback = run.world().frame || !span.Contains(0.0) ? span.begin : 0.0;
  const double depart = request.depart_time.value_or(fallback);
  if (!span.Contains(depart)) {
    return OutOfRange("depart_time: " + run.FormatTime(depart) + " is outside the forecast's " +
                      run.FormatTime(span.begin) + " to " + run.FormatTime(span.end));
  }
  return depart;
}

}  // namespace

std::string_view BeyondForecastName(BeyondForecast beyond) {
  return beyond == BeyondForecast::kHoldLast ? "hold-last" : "fail";
}

std::optional<BeyondForecast> ParseBeyondForecast(std::string_view name) {
  if (name == "fail") return BeyondForecast::kFail;
  if (name == "hold-last") return BeyondForecast::kHoldLast;
  return std::nullopt;
}

std::string_view MissionOutcomeName(MissionOutcome outcome) {
  switch (outcome) {
    case MissionOutcome::kReached:
      return "reached";
    case MissionOutcome::kApproximate:
      return "approximate";
    case MissionOutcome::kUnreachable:
      return "unreachable";
  }
  return "unknown";
}

Result<MissionResult> PlanMission(const MissionRequest& request, ThreadPool* pool,
                                  const MissionProgressCallback& progress,
                                  const StopCondition& stop) {
  if (Status s = ValidateScalars(request); !s.ok()) return s;
  ProgressReporter reporter(progress);
  reporter.Report(MissionStage::kPreparing, 0.0, 0, "building the field");
  Result<MissionGeometry> geometry = BuildMissionGeometry(request);
  if (!geometry.ok()) return geometry.status();
  MissionRun run(request, std::move(geometry).value(), reporter, stop);

  if (!request.departure_window) {
    const Result<double> depart = DepartureTime(request, run);
    if (!depart.ok()) return depart.status();
    return run.PlanFrom(*depart);
  }
  const DepartureWindow& window = *request.departure_window;
  const TimeWindow span = run.world().forecast_span;
  if (!span.Contains(window.begin) || !span.Contains(window.end)) {
    return OutOfRange("departure_window: " + run.FormatTime(window.begin) + " to " +
                      run.FormatTime(window.end) + " is not inside the forecast's " +
                      run.FormatTime(span.begin) + " to " + run.FormatTime(span.end));
  }
  const double sample_spacing =
      window.sample_grid_spacing > 0.0 ? window.sample_grid_spacing : request.grid_spacing;
  const DepartureEvaluator sample = [&](double t, const StopCondition& s) {
    return run.EvaluateDeparture(t, sample_spacing, s);
  };
  const DepartureEvaluator refine = [&](double t, const StopCondition& s) {
    return run.EvaluateDeparture(t, request.grid_spacing, s);
  };
  DepartureOptions options;
  options.window_begin = window.begin;
  options.window_end = window.end;
  options.step = window.step;
  options.time_tolerance =
      window.time_tolerance > 0.0 ? window.time_tolerance : window.step / 100.0;
  // Samples on a coarser graph only point to where to look: only the plan's own graph may win.
  options.samples_are_candidates = sample_spacing == request.grid_spacing;
  // The departure search is most of the work: it reports the first 80 % of the mission.
  const DepartureProgressCallback on_sample = [&](const DepartureProgress& p) {
    const double done = p.evaluations_planned > 0
                            ? static_cast<double>(p.evaluations_done) / p.evaluations_planned
                            : 0.0;
    reporter.Report(MissionStage::kDeparture, 0.8 * std::min(done, 1.0), 0,
                    "departure " + run.FormatTime(p.sample.depart_time) + ": " +
                        (p.sample.travel_time ? FormatNumber(*p.sample.travel_time)
                                              : "excluded, " + p.sample.excluded_reason),
                    p);
  };
  Result<DepartureResult> best = OptimizeDeparture(sample, refine, options, pool, on_sample, stop);
  if (!best.ok()) return best.status();
  // Cut short (during the departure search, or in the final plan's search): the best
  // departure's own evaluated route, re-flown.
  std::optional<Result<MissionResult>> planned;
  if (IsStop(best->termination)) {
    planned = run.PlanKept(best->best_depart_time, MissionStage::kDeparture);
  } else {
    planned = run.PlanFrom(best->best_depart_time);
    const StatusCode code = planned->ok() ? StatusCode::kOk : planned->status().code();
    if ((code == StatusCode::kCancelled || code == StatusCode::kDeadlineExceeded) &&
        stop.ShouldStop()) {
      if (std::optional<Result<MissionResult>> kept =
              run.PlanKept(best->best_depart_time, MissionStage::kSearching)) {
        planned = std::move(kept);
      }
    }
  }
  if (!planned) return Internal("no route was kept for the best departure");
  if (!planned->ok()) return planned->status();
  MissionResult& result = planned->value();
  result.plan.stats.searches += static_cast<std::size_t>(best->searches);
  result.departure = std::move(best).value();
  return std::move(result);
}

}  // namespace zermelo::core
