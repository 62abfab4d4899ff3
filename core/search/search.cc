#include "core/search/search.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <queue>
#include <string>

#include "core/common/format.h"
#include "core/search/zermelo_course.h"

namespace zermelo::core {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr VertexId kNoVertex = -1;
constexpr int kStopPollInterval = 64;

struct QueueEntry {
  double key;
  VertexId vertex;
  // Min-heap order with ties broken by vertex id, so results are deterministic.
  bool operator>(const QueueEntry& other) const {
    return key > other.key || (key == other.key && vertex > other.vertex);
  }
};

// The first edge's cone with zermelo_open_terminals (see KeepsEdge).
constexpr double kHalfPlane = 0.5 * std::numbers::pi;

double AngleBetween(double a, double b) {
  double d = std::fmod(std::abs(a - b), 2.0 * std::numbers::pi);
  return d > std::numbers::pi ? 2.0 * std::numbers::pi - d : d;
}

// One run of the search over the grid plus up to two terminal vertices.
class TveSearch {
 public:
  TveSearch(const SearchProblem& problem, const SearchOptions& options, const StopCondition& stop,
            bool prune)
      : problem_(problem),
        graph_(*problem.graph),
        options_(options),
        stop_(stop),
        prune_(prune),
        probe_(*problem.field, problem.depth_m),
        cost_(problem.cost, probe_) {
    const auto n = static_cast<VertexId>(graph_.vertex_count());
    start_ = Terminal(problem.start, n);
    goal_ = Terminal(problem.goal, n + 1);
    start_near_ = graph_.Nearest(problem.start);
    goal_near_ = graph_.Nearest(problem.goal);
    const auto size = static_cast<std::size_t>(n) + 2;
    arrival_.assign(size, kInf);
    predecessor_.assign(size, kNoVertex);
    closed_.assign(size, 0);
    time_end_ = problem.field->Span().end;
    for (const GridOffset& offset : graph_.offsets()) {
      const Vec2 delta = graph_.spacing() * Vec2(offset.di, offset.dj);
      edge_length_.push_back(delta.norm());
      edge_direction_.emplace_back(delta / delta.norm());
    }
    if (options.heuristic()) {
      const double bound =
          problem.field->SpeedBound(problem.field->Domain(), {problem.depart_time, time_end_});
      inverse_max_speed_ = 1.0 / (problem.cost.speed + bound);
    }
  }

  SearchResult Run();

 private:
  // A point that is a vertex (within a tiny tolerance) is that vertex, otherwise a terminal.
  VertexId Terminal(const Vec2& p, VertexId terminal_id) const {
    const VertexId nearest = graph_.Nearest(p);
    const double tolerance = 1e-9 * graph_.spacing();
    return (graph_.Position(nearest) - p).norm() <= tolerance ? nearest : terminal_id;
  }
  bool IsGridVertex(VertexId v) const { return v < static_cast<VertexId>(graph_.vertex_count()); }
  // The mission's own points for start and goal, even where they coincide with a vertex.
  Vec2 Position(VertexId v) const {
    if (v == start_) return problem_.start;
    if (v == goal_) return problem_.goal;
    return graph_.Position(v);
  }
  double Heuristic(VertexId v) const {
    return inverse_max_speed_ * (Position(v) - problem_.goal).norm();
  }
  // Whether grid vertex v lies on the stencil around the goal's nearest vertex.
  bool NextToGoal(VertexId v) const;
  // Whether stencil edges into grid vertex v (kNoVertex: none) escape the pruning: with
  // zermelo_open_terminals, those into the goal's stencil, through which alone the graph reaches
  // an off-grid goal (or into the goal vertex and its stencil), so the route turns into them as the
  // grid dictates rather than as the continuous optimum would.
  bool ApproachesGoal(VertexId v) const {
    return options_.zermelo_open_terminals && v != kNoVertex && OnGoalStencil(v);
  }
  // Whether grid vertex v is the goal's nearest vertex or on its stencil.
  bool OnGoalStencil(VertexId v) const;
  void Settle(VertexId u);
  void Relax(VertexId u, VertexId v, const Vec2& x_u, const Vec2& w_u);
  // Whether the pruning keeps stencil edge k at a vertex with the predicted course and gradient.
  bool KeepsEdge(int k, const PredictedCourse& course, const VelocityGradient& gradient,
                 bool first_edge) const;

  const SearchProblem& problem_;
  const GridGraph& graph_;
  const SearchOptions& options_;
  const StopCondition& stop_;
  bool prune_;
  FieldProbe probe_;
  EdgeCost cost_;
  VertexId start_ = kNoVertex;
  VertexId goal_ = kNoVertex;
  VertexId start_near_ = kNoVertex;
  VertexId goal_near_ = kNoVertex;
  double time_end_ = kInf;
  double inverse_max_speed_ = 0.0;    // 0 turns the heuristic off
  std::vector<Vec2> edge_direction_;  // unit vector of each stencil edge
  std::vector<double> edge_length_;
  std::vector<double> arrival_;
  std::vector<VertexId> predecessor_;
  std::vector<std::uint8_t> closed_;
  std::priority_queue<QueueEntry, std::vector<QueueEntry>, std::greater<>> queue_;
  std::uint64_t settled_ = 0;
};

bool TveSearch::NextToGoal(VertexId v) const {
  if (goal_ == goal_near_) return false;  // the goal is a vertex: ordinary edges reach it
  return OnGoalStencil(v);
}

bool TveSearch::OnGoalStencil(VertexId v) const {
  const int di = std::abs(graph_.I(v) - graph_.I(goal_near_));
  const int dj = std::abs(graph_.J(v) - graph_.J(goal_near_));
  if (di == 0 && dj == 0) return true;
  return std::max(di, dj) <= graph_.sectors() && std::gcd(di, dj) == 1;
}

void TveSearch::Relax(VertexId u, VertexId v, const Vec2& x_u, const Vec2& w_u) {
  const double d_u = arrival_[static_cast<std::size_t>(u)];
  auto& d_v = arrival_[static_cast<std::size_t>(v)];
  if (options_.skip_non_improving() && (closed_[static_cast<std::size_t>(v)] != 0 || d_u >= d_v)) {
    return;
  }
  const Vec2 x_v = Position(v);
  if (problem_.obstacles != nullptr && problem_.obstacles->SegmentBlocked(x_u, x_v)) return;
  // Only an arrival before both d[v] and the end of the field's time span is of use.
  const std::optional<double> w =
      cost_.TravelTime(x_u, x_v, d_u, w_u, std::min(d_v, time_end_) - d_u);
  if (!w) return;
  const double candidate = d_u + *w;
  if (candidate > time_end_ || !(candidate < d_v)) return;
  d_v = candidate;
  predecessor_[static_cast<std::size_t>(v)] = u;
  queue_.push({candidate + (inverse_max_speed_ > 0.0 ? Heuristic(v) : 0.0), v});
}

bool TveSearch::KeepsEdge(int k, const PredictedCourse& course, const VelocityGradient& gradient,
                          bool first_edge) const {
  const auto index = static_cast<std::size_t>(k);
  const double off = AngleBetween(graph_.offsets()[index].angle_rad, course.course_rad);
  // After the first edge, the edge only says which half-plane the route set off into.
  const double half_angle = first_edge && options_.zermelo_open_terminals
                                ? std::max(options_.zermelo_half_angle_rad, kHalfPlane)
                                : options_.zermelo_half_angle_rad;
  if (off <= half_angle) return true;
  if (options_.zermelo_widening <= 0.0) return false;
  // The current's change along the edge, to first order, can turn the ground velocity g by up to
  // asin(|dw| / |g|): wide where the edge runs into or out of a jet, and where |g| is small (a
  // current near or above the vehicle's speed) whatever the change.
  const Vec2& e = edge_direction_[index];
  const Vec2 change(gradient.u_x * e.x() + gradient.u_y * e.y(),
                    gradient.v_x * e.x() + gradient.v_y * e.y());
  const double drift = options_.zermelo_widening * edge_length_[index] * change.norm();
  const double ground = course.ground_velocity.norm();
  if (drift >= ground) return true;  // it can turn g any way: no prediction to prune by
  return off <= half_angle + std::asin(drift / ground);
}

void TveSearch::Settle(VertexId u) {
  const Vec2 x_u = Position(u);
  const double d_u = arrival_[static_cast<std::size_t>(u)];
  const VertexId p = predecessor_[static_cast<std::size_t>(u)];
  const bool predict = prune_ && p != kNoVertex && !(u == start_ && !IsGridVertex(u));
  // The current at u, shared by every edge leaving u; its gradient only for the pruning (one
  // current model call either way).
  const CurrentSample at_u =
      predict ? probe_.VelocityAndGradient(x_u, d_u) : CurrentSample{probe_.Velocity(x_u, d_u), {}};
  const Vec2& w_u = at_u.velocity;

  if (u == start_ && !IsGridVertex(u)) {
    // The start terminal reaches its nearest vertex and that vertex's stencil.
    Relax(u, start_near_, x_u, w_u);
    for (int k = 0; k < static_cast<int>(graph_.offsets().size()); ++k) {
      const VertexId v = graph_.Neighbour(start_near_, k);
      if (v != kNoVertex) Relax(u, v, x_u, w_u);
    }
    if (!IsGridVertex(goal_) &&
        (problem_.goal - x_u).norm() <= graph_.sectors() * graph_.spacing()) {
      Relax(u, goal_, x_u, w_u);
    }
    return;
  }

  std::optional<PredictedCourse> course;
  if (predict) {
    const ZermeloCourseInput input{Position(p),
                                   arrival_[static_cast<std::size_t>(p)],
                                   x_u,
                                   d_u,
                                   w_u,
                                   problem_.cost.speed,
                                   options_.zermelo_steps};
    course = OptimalCourseAtEdgeEnd(probe_, input);
  }
  const auto& offsets = graph_.offsets();
  for (int k = 0; k < static_cast<int>(offsets.size()); ++k) {
    const VertexId v = graph_.Neighbour(u, k);
    if (course && !KeepsEdge(k, *course, at_u.gradient, /*first_edge=*/p == start_) &&
        !ApproachesGoal(v)) {
      continue;
    }
    if (v != kNoVertex) Relax(u, v, x_u, w_u);
  }
  if (NextToGoal(u)) Relax(u, goal_, x_u, w_u);
}

SearchResult TveSearch::Run() {
  SearchResult result;
  arrival_[static_cast<std::size_t>(start_)] = problem_.depart_time;
  queue_.push(
      {problem_.depart_time + (inverse_max_speed_ > 0.0 ? Heuristic(start_) : 0.0), start_});
  int until_poll = kStopPollInterval;
  bool reached = false;
  while (!queue_.empty()) {
    if (--until_poll == 0) {
      until_poll = kStopPollInterval;
      if (problem_.on_progress) problem_.on_progress(settled_);
      if (stop_.ShouldStop()) {
        result.outcome = SearchOutcome::kStopped;
        break;
      }
    }
    const QueueEntry top = queue_.top();
    queue_.pop();
    const auto u = static_cast<std::size_t>(top.vertex);
    if (closed_[u] != 0) continue;  // a stale entry
    closed_[u] = 1;
    ++settled_;
    if (top.vertex == goal_) {
      reached = true;
      break;
    }
    Settle(top.vertex);
  }
  if (reached) {
    result.outcome = SearchOutcome::kReached;
    for (VertexId v = goal_; v != kNoVertex; v = predecessor_[static_cast<std::size_t>(v)]) {
      result.path.push_back({Position(v), arrival_[static_cast<std::size_t>(v)]});
    }
    std::reverse(result.path.begin(), result.path.end());
    result.travel_time = arrival_[static_cast<std::size_t>(goal_)] - problem_.depart_time;
  } else if (result.outcome != SearchOutcome::kStopped) {
    result.outcome = SearchOutcome::kUnreachable;
  }
  result.stats.cost_function_calls = cost_.calls();
  result.stats.current_model_calls = probe_.calls();
  result.stats.settled_vertices = settled_;
  return result;
}

Status ValidateProblem(const SearchProblem& problem) {
  if (problem.graph == nullptr || problem.field == nullptr) {
    return InvalidArgument("search needs a graph and a field");
  }
  if (Status status = problem.cost.Validate(); !status.ok()) return status;
  const auto check_point = [&](const Vec2& p, const char* name) -> Status {
    if (!p.allFinite()) return InvalidArgument(std::string(name) + " must be finite");
    if (!problem.graph->Bounds().Contains(p) || !problem.field->Domain().Contains(p)) {
      return OutOfRange(std::string(name) + " (" + FormatNumber(p.x()) + ", " +
                        FormatNumber(p.y()) + ") is outside the planning area");
    }
    if (problem.obstacles != nullptr && problem.obstacles->PointBlocked(p)) {
      return InvalidArgument(std::string(name) + " lies on an obstacle");
    }
    return OkStatus();
  };
  if (Status status = check_point(problem.start, "start"); !status.ok()) return status;
  if (Status status = check_point(problem.goal, "goal"); !status.ok()) return status;
  if (!std::isfinite(problem.depart_time)) return InvalidArgument("depart_time must be finite");
  if (!problem.field->Span().Contains(problem.depart_time)) {
    return OutOfRange("depart_time " + FormatNumber(problem.depart_time) +
                      " is outside the field's time span");
  }
  return OkStatus();
}

}  // namespace

std::string_view SearchMethodName(SearchMethod method) {
  switch (method) {
    case SearchMethod::kTve:
      return "tve";
    case SearchMethod::kItve:
      return "itve";
    case SearchMethod::kAStarTve:
      return "atve";
    case SearchMethod::kZTve:
      return "ztve";
    case SearchMethod::kZAStarTve:
      return "zatve";
  }
  return "unknown";
}

std::optional<SearchMethod> ParseSearchMethod(std::string_view name) {
  for (SearchMethod m : {SearchMethod::kTve, SearchMethod::kItve, SearchMethod::kAStarTve,
                         SearchMethod::kZTve, SearchMethod::kZAStarTve}) {
    if (SearchMethodName(m) == name) return m;
  }
  return std::nullopt;
}

std::string_view SearchOutcomeName(SearchOutcome outcome) {
  switch (outcome) {
    case SearchOutcome::kReached:
      return "reached";
    case SearchOutcome::kUnreachable:
      return "unreachable";
    case SearchOutcome::kStopped:
      return "stopped";
  }
  return "unknown";
}

Status SearchOptions::Validate() const {
  if (!(zermelo_half_angle_rad > 0.0) || zermelo_half_angle_rad > std::numbers::pi) {
    return InvalidArgument("zermelo_half_angle_rad must be in (0, pi]");
  }
  if (!(zermelo_widening >= 0.0) || zermelo_widening > 100.0) {
    return InvalidArgument("zermelo_widening must be in [0, 100]");
  }
  if (zermelo_steps < 1 || zermelo_steps > 64) {
    return InvalidArgument("zermelo_steps must be in [1, 64]");
  }
  return OkStatus();
}

Result<SearchResult> Search(const SearchProblem& problem, const SearchOptions& options,
                            const StopCondition& stop) {
  if (Status status = options.Validate(); !status.ok()) return status;
  if (Status status = ValidateProblem(problem); !status.ok()) return status;
  const auto started = std::chrono::steady_clock::now();
  SearchResult result = TveSearch(problem, options, stop, options.zermelo()).Run();
  if (options.zermelo() && result.outcome == SearchOutcome::kUnreachable) {
    const SearchStats pruned = result.stats;
    result = TveSearch(problem, options, stop, /*prune=*/false).Run();
    result.stats.cost_function_calls += pruned.cost_function_calls;
    result.stats.current_model_calls += pruned.current_model_calls;
    result.stats.settled_vertices += pruned.settled_vertices;
    result.stats.zermelo_fallback = true;
  }
  result.stats.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace zermelo::core
