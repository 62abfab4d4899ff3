#include "core/route/smoothing.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

namespace zermelo::core {
namespace {

// Allowance of the comparisons for integration noise, as a fraction of the edge tolerance times
// the travel time: EdgeCost flies collinear legs to about 5e-3 of its tolerance apart (5e-8 at the
// default 1e-5), and a collinear merge must not fail on that.
constexpr double kSlackPerTolerance = 1e-2;

// A polyline and the arrival times at its points as currently flown.
struct FlownPolyline {
  std::vector<Vec2> points;
  std::vector<double> times;
};

// One pass of checks II-VI over `route`; false when `stop` fired (route is then unchanged or
// partly merged, still consistent).
// `latest` bounds the goal's arrival over all passes, so the slack cannot accumulate.
bool SmoothPass(FlownPolyline& route, LegFlyer& flyer, double slack, double latest,
                const StopCondition& stop) {
  std::vector<Vec2>& points = route.points;
  std::vector<double>& times = route.times;
  std::size_t anchor = 0;  // the last waypoint kept
  while (anchor + 2 < points.size()) {
    if (stop.ShouldStop()) return false;
    const std::size_t candidate = anchor + 2;
    // III and IV: straight from the anchor, no later at the candidate than via anchor + 1.
    const std::optional<double> direct = flyer.FlyLeg(
        points[anchor], points[candidate], times[anchor], times[candidate] - times[anchor] + slack);
    std::optional<std::vector<double>> rest;
    if (direct && times[anchor] + *direct <= times[candidate] + slack) {
      // V: the rest of the path from the earlier arrival reaches the goal no later.
      rest = flyer.FlyFrom(points, candidate, times[anchor] + *direct);
      if (rest && !(rest->back() <= std::min(times.back() + slack, latest))) rest.reset();
    }
    if (!rest) {
      ++anchor;  // VI: keep anchor + 1 and merge on from it
      continue;
    }
    points.erase(points.begin() + static_cast<std::ptrdiff_t>(anchor) + 1,
                 points.begin() + static_cast<std::ptrdiff_t>(candidate));
    times.resize(anchor + 1);
    times.insert(times.end(), rest->begin(), rest->end());
  }
  return true;
}

}  // namespace

Status ValidatePathToFly(const std::vector<PathPoint>& path, const FlightContext& context) {
  if (Status status = ValidateFlightContext(context); !status.ok()) return status;
  if (path.size() < 2) {
    return InvalidArgument("path: needs at least 2 points (got " + std::to_string(path.size()) +
                           ")");
  }
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (!path[i].position.allFinite()) {
      return InvalidArgument("path: point " + std::to_string(i) + " must be finite");
    }
  }
  if (!std::isfinite(path.front().time)) return InvalidArgument("path: start time must be finite");
  return OkStatus();
}

Status StopStatus(const StopCondition& stop) {
  return stop.Cancelled() ? Status(StatusCode::kCancelled, "smoothing cancelled")
                          : Status(StatusCode::kDeadlineExceeded, "smoothing deadline exceeded");
}

Result<SmoothedPath> SmoothPath(const std::vector<PathPoint>& path, const FlightContext& context,
                                const StopCondition& stop) {
  if (Status status = ValidatePathToFly(path, context); !status.ok()) return status;
  FlownPolyline route;
  route.points.reserve(path.size());
  for (const PathPoint& point : path) route.points.push_back(point.position);
  LegFlyer flyer(context);
  std::optional<std::vector<double>> times = flyer.FlyFrom(route.points, 0, path.front().time);
  if (!times) return InvalidArgument("path: cannot be flown in this context");
  route.times = std::move(*times);
  const double slack = kSlackPerTolerance * context.cost.relative_tolerance *
                       std::abs(route.times.back() - route.times.front());
  const double latest = route.times.back() + slack;

  SmoothedPath result;
  std::size_t before = 0;
  while (route.points.size() != before) {
    before = route.points.size();
    if (!SmoothPass(route, flyer, slack, latest, stop)) {
      result.stats.termination = StopTermination(stop);
      break;
    }
    ++result.stats.passes;
  }
  result.path.reserve(route.points.size());
  for (std::size_t i = 0; i < route.points.size(); ++i) {
    result.path.push_back({route.points[i], route.times[i]});
  }
  result.stats.legs_flown = flyer.legs_flown();
  result.stats.current_model_calls = flyer.current_model_calls();
  return result;
}

}  // namespace zermelo::core
