#include "core/graph/grid_graph.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "core/common/format.h"

namespace zermelo::core {

std::vector<GridOffset> SectorOffsets(int sectors) {
  std::vector<GridOffset> offsets;
  for (int dj = -sectors; dj <= sectors; ++dj) {
    for (int di = -sectors; di <= sectors; ++di) {
      if (std::gcd(std::abs(di), std::abs(dj)) != 1) continue;  // also drops (0, 0)
      offsets.push_back({di, dj, std::atan2(static_cast<double>(dj), static_cast<double>(di))});
    }
  }
  std::sort(offsets.begin(), offsets.end(),
            [](const GridOffset& a, const GridOffset& b) { return a.angle_rad < b.angle_rad; });
  return offsets;
}

GridGraph::GridGraph(Vec2 origin, double spacing, int nx, int ny, int sectors)
    : origin_(std::move(origin)),
      spacing_(spacing),
      nx_(nx),
      ny_(ny),
      sectors_(sectors),
      offsets_(SectorOffsets(sectors)) {}

Result<GridGraph> GridGraph::Create(const Box& area, double spacing, int sectors) {
  if (!(spacing > 0.0) || !std::isfinite(spacing)) {
    return InvalidArgument("grid spacing must be a positive number (got " + FormatNumber(spacing) +
                           ")");
  }
  if (sectors < 1 || sectors > 8) {
    return InvalidArgument("sectors must be between 1 and 8 (got " + std::to_string(sectors) + ")");
  }
  const Vec2 size = area.max - area.min;
  if (!(size.x() >= 0.0) || !(size.y() >= 0.0) || !size.allFinite()) {
    return InvalidArgument("grid area must be a finite, non-empty rectangle");
  }
  // A vertex on the far edge when the spacing divides the size (up to rounding).
  const double cells_x = std::floor(size.x() / spacing + 1e-9);
  const double cells_y = std::floor(size.y() / spacing + 1e-9);
  constexpr double kMaxVertices = 2.0e9;
  if ((cells_x + 1.0) * (cells_y + 1.0) > kMaxVertices) {
    return InvalidArgument("grid spacing " + FormatNumber(spacing) +
                           " gives more than 2e9 vertices");
  }
  return GridGraph(area.min, spacing, static_cast<int>(cells_x) + 1, static_cast<int>(cells_y) + 1,
                   sectors);
}

std::int64_t GridGraph::EdgeCount() const {
  std::int64_t edges = 0;
  for (const GridOffset& o : offsets_) {
    const std::int64_t along_x = std::max(0, nx_ - std::abs(o.di));
    const std::int64_t along_y = std::max(0, ny_ - std::abs(o.dj));
    edges += along_x * along_y;
  }
  return edges;
}

VertexId GridGraph::Nearest(const Vec2& p) const {
  const Vec2 cell = (p - origin_) / spacing_;
  const int i = std::clamp(static_cast<int>(std::lround(cell.x())), 0, nx_ - 1);
  const int j = std::clamp(static_cast<int>(std::lround(cell.y())), 0, ny_ - 1);
  return Id(i, j);
}

}  // namespace zermelo::core
