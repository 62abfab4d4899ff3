#include "core/control/trajectory_legs.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <queue>

namespace zermelo::core {
namespace {

// Distance from p to the segment a-b.
double SegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double length2 = d.squaredNorm();
  if (length2 == 0.0) return (p - a).norm();
  const double f = std::clamp((p - a).dot(d) / length2, 0.0, 1.0);
  return (p - (a + f * d)).norm();
}

// A leg between trajectory points first and last, and its furthest point.
struct Span {
  std::size_t first = 0;
  std::size_t last = 0;
  std::size_t furthest = 0;
  double deviation = 0.0;
  bool operator<(const Span& other) const { return deviation < other.deviation; }
};

Span MakeSpan(const std::vector<TrajectoryPoint>& trajectory, std::size_t first, std::size_t last) {
  Span span{first, last, first, 0.0};
  for (std::size_t i = first + 1; i < last; ++i) {
    const double d = SegmentDistance(trajectory[i].position, trajectory[first].position,
                                     trajectory[last].position);
    if (d > span.deviation) {
      span.deviation = d;
      span.furthest = i;
    }
  }
  return span;
}

}  // namespace

std::vector<std::size_t> TrajectoryWaypoints(const std::vector<TrajectoryPoint>& trajectory,
                                             int max_waypoints, double tolerance) {
  if (trajectory.empty()) return {};
  if (trajectory.size() == 1) return {0};
  const auto cap = static_cast<std::size_t>(std::max(2, max_waypoints));
  std::vector<bool> chosen(trajectory.size(), false);
  chosen.front() = true;
  chosen.back() = true;
  std::size_t count = 2;
  std::priority_queue<Span> spans;
  spans.push(MakeSpan(trajectory, 0, trajectory.size() - 1));
  while (count < cap && !spans.empty()) {
    const Span span = spans.top();
    spans.pop();
    if (!(span.deviation > tolerance)) break;  // the worst leg is good enough: so are the others
    chosen[span.furthest] = true;
    ++count;
    spans.push(MakeSpan(trajectory, span.first, span.furthest));
    spans.push(MakeSpan(trajectory, span.furthest, span.last));
  }
  std::vector<std::size_t> indices;
  indices.reserve(count);
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    if (chosen[i]) indices.push_back(i);
  }
  return indices;
}

bool SplitTrajectoryLeg(const std::vector<TrajectoryPoint>& trajectory,
                        std::vector<std::size_t>& indices, std::size_t k) {
  if (k + 1 >= indices.size()) return false;
  const std::size_t first = indices[k];
  const std::size_t last = indices[k + 1];
  if (last <= first + 1) return false;
  const double middle = 0.5 * (trajectory[first].t + trajectory[last].t);
  std::size_t split = first + 1;
  for (std::size_t i = first + 1; i < last; ++i) {
    if (std::abs(trajectory[i].t - middle) < std::abs(trajectory[split].t - middle)) split = i;
  }
  indices.insert(indices.begin() + static_cast<std::ptrdiff_t>(k + 1), split);
  return true;
}

}  // namespace zermelo::core
