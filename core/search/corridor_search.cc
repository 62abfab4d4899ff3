#include "core/search/corridor_search.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "core/common/format.h"
#include "core/graph/corridor_obstacles.h"

namespace zermelo::core {
namespace {

Status StopStatus(const StopCondition& stop) {
  if (stop.Cancelled()) return {StatusCode::kCancelled, "corridor search cancelled"};
  return {StatusCode::kDeadlineExceeded, "corridor search stopped at its deadline"};
}

void AddStats(const SearchStats& part, SearchStats& total) {
  total.cost_function_calls += part.cost_function_calls;
  total.current_model_calls += part.current_model_calls;
  total.settled_vertices += part.settled_vertices;
  total.zermelo_fallback = total.zermelo_fallback || part.zermelo_fallback;
}

Vec2 ClampTo(const Box& box, const Vec2& p) {
  return {std::clamp(p.x(), box.min.x(), box.max.x()), std::clamp(p.y(), box.min.y(), box.max.y())};
}

// The part of `full` over `area` grown outwards to full's lattice and clipped to its bounds: the
// same origin lattice, so every vertex is one of full's.
Result<GridGraph> SubGrid(const GridGraph& full, const Box& area) {
  const double h = full.spacing();
  // A small slack so that a bound on the lattice does not round to the next vertex outwards.
  const auto low = [h](double value, double origin, int n) {
    return static_cast<int>(std::clamp(std::floor((value - origin) / h + 1e-9), 0.0, n - 1.0));
  };
  const auto high = [h](double value, double origin, int n) {
    return static_cast<int>(std::clamp(std::ceil((value - origin) / h - 1e-9), 0.0, n - 1.0));
  };
  const Vec2& o = full.origin();
  const int i0 = low(area.min.x(), o.x(), full.nx());
  const int i1 = std::max(i0, high(area.max.x(), o.x(), full.nx()));
  const int j0 = low(area.min.y(), o.y(), full.ny());
  const int j1 = std::max(j0, high(area.max.y(), o.y(), full.ny()));
  const Vec2 min = o + Vec2(i0 * h, j0 * h);
  return GridGraph::Create({min, min + Vec2((i1 - i0) * h, (j1 - j0) * h)}, h, full.sectors());
}

// Everything one call accumulates.
class CorridorRun {
 public:
  CorridorRun(const SearchProblem& problem, const SearchOptions& options,
              const CorridorOptions& corridor, const StopCondition& stop)
      : problem_(problem), options_(options), corridor_(corridor), stop_(stop) {}

  Result<CorridorResult> Run();

 private:
  // The full fine search: Search()'s own errors for a bad problem, else its answer.
  Result<CorridorResult> Full();
  Result<CorridorResult> Finish(SearchResult result);

  const SearchProblem& problem_;
  const SearchOptions& options_;
  const CorridorOptions& corridor_;
  const StopCondition& stop_;
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
  CorridorResult out_;
  SearchStats earlier_;  // of the searches before the last one
};

Result<CorridorResult> CorridorRun::Finish(SearchResult result) {
  AddStats(earlier_, result.stats);
  result.stats.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  out_.result = std::move(result);
  return std::move(out_);
}

Result<CorridorResult> CorridorRun::Full() {
  Result<SearchResult> full = Search(problem_, options_, stop_);
  if (!full.ok()) return full.status();
  if (full->outcome == SearchOutcome::kStopped) return StopStatus(stop_);
  out_.fell_back = true;
  return Finish(std::move(full).value());
}

Result<CorridorResult> CorridorRun::Run() {
  const GridGraph* fine = problem_.graph;
  // Whatever Search() would reject, it rejects with its own message.
  if (fine == nullptr || problem_.field == nullptr || !options_.Validate().ok() ||
      !problem_.start.allFinite() || !problem_.goal.allFinite() ||
      !fine->Bounds().Contains(problem_.start) || !fine->Bounds().Contains(problem_.goal)) {
    return Full();
  }
  out_.full_vertices = fine->vertex_count();

  const double coarse_spacing =
      corridor_.coarse_spacing > 0.0 ? corridor_.coarse_spacing : 4.0 * fine->spacing();
  const int coarse_sectors =
      corridor_.coarse_sectors > 0 ? corridor_.coarse_sectors : fine->sectors();
  Result<GridGraph> coarse = GridGraph::Create(fine->Bounds(), coarse_spacing, coarse_sectors);
  if (!coarse.ok()) return InvalidArgument("coarse_spacing: " + coarse.status().message());
  out_.coarse_vertices = coarse->vertex_count();
  // The coarse grid may stop short of the fine one's far edges: start and goal move onto it.
  SearchProblem coarse_problem = problem_;
  coarse_problem.graph = &*coarse;
  coarse_problem.start = ClampTo(coarse->Bounds(), problem_.start);
  coarse_problem.goal = ClampTo(coarse->Bounds(), problem_.goal);
  Result<SearchResult> coarse_result = Search(coarse_problem, options_, stop_);
  // A problem the fine graph may still solve (a moved start on an obstacle) or an error of
  // Search()'s own: the full search tells which.
  if (!coarse_result.ok()) return Full();
  if (coarse_result->outcome == SearchOutcome::kStopped) return StopStatus(stop_);
  out_.coarse = std::move(coarse_result).value();
  AddStats(out_.coarse.stats, earlier_);
  if (out_.coarse.outcome != SearchOutcome::kReached) return Full();

  std::vector<Vec2> polyline;
  polyline.reserve(out_.coarse.path.size() + 2);
  polyline.push_back(problem_.start);
  for (const PathPoint& point : out_.coarse.path) polyline.push_back(point.position);
  polyline.push_back(problem_.goal);
  Box area{polyline.front(), polyline.front()};
  for (const Vec2& p : polyline) {
    area.min = area.min.cwiseMin(p);
    area.max = area.max.cwiseMax(p);
  }
  const Vec2 margin(corridor_.width, corridor_.width);
  Result<GridGraph> sub = SubGrid(*fine, {area.min - margin, area.max + margin});
  if (!sub.ok()) return Full();
  out_.fine_vertices = sub->vertex_count();
  const CorridorObstacles mask(*sub, std::move(polyline), corridor_.width, problem_.obstacles);
  out_.inside_vertices = mask.inside_count();

  SearchProblem fine_problem = problem_;
  fine_problem.graph = &*sub;
  fine_problem.obstacles = &mask;
  Result<SearchResult> in_corridor = Search(fine_problem, options_, stop_);
  // Start or goal a rounding outside the sub-grid: the full search answers.
  if (!in_corridor.ok()) return Full();
  if (in_corridor->outcome == SearchOutcome::kStopped) return StopStatus(stop_);
  if (in_corridor->outcome != SearchOutcome::kReached) {
    AddStats(in_corridor->stats, earlier_);
    return Full();
  }
  return Finish(std::move(in_corridor).value());
}

}  // namespace

Status CorridorOptions::Validate() const {
  if (!(width > 0.0) || !std::isfinite(width)) {
    return InvalidArgument("width: must be a positive number (got " + FormatNumber(width) + ")");
  }
  if (!(coarse_spacing >= 0.0) || !std::isfinite(coarse_spacing)) {
    return InvalidArgument(
        "coarse_spacing: must be 0 (4 x the fine spacing) or a positive number (got " +
        FormatNumber(coarse_spacing) + ")");
  }
  if (coarse_sectors < 0 || coarse_sectors > 8) {
    return InvalidArgument("coarse_sectors: must be 0 (the fine graph's) or in [1, 8] (got " +
                           std::to_string(coarse_sectors) + ")");
  }
  return OkStatus();
}

Result<CorridorResult> CorridorSearch(const SearchProblem& problem, const SearchOptions& options,
                                      const CorridorOptions& corridor, const StopCondition& stop) {
  if (Status status = corridor.Validate(); !status.ok()) return status;
  return CorridorRun(problem, options, corridor, stop).Run();
}

}  // namespace zermelo::core
