// GridGraph: the implicit geometric graph of the TVE searches (paper section 2.1).
//
// Vertices sit on a uniform rectangular grid; each vertex connects to the offsets (i, j) with
// max(|i|, |j|) <= sectors and gcd(|i|, |j|) = 1: 8, 16 and 32 neighbours for 1, 2 and 3 sectors.
// Nothing is stored per vertex or edge: neighbours are generated on the fly, so the graph costs a
// few bytes whatever its size. Immutable after construction; safe to share between threads.
#pragma once

#include <cstdint>
#include <vector>

#include "core/common/status.h"
#include "core/common/vec2.h"

namespace zermelo::core {

using VertexId = std::int32_t;

// One edge direction of the stencil.
struct GridOffset {
  int di = 0;
  int dj = 0;
  double angle_rad = 0.0;  // counter-clockwise from +x
};

// The stencil of an n-sector grid, sorted by angle. Needs 1 <= sectors <= 8.
std::vector<GridOffset> SectorOffsets(int sectors);

class GridGraph {
 public:
  // The grid with `spacing` between vertices, anchored at area.min and covering `area`.
  static Result<GridGraph> Create(const Box& area, double spacing, int sectors);

  std::int64_t vertex_count() const { return static_cast<std::int64_t>(nx_) * ny_; }
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  double spacing() const { return spacing_; }
  int sectors() const { return sectors_; }
  const Vec2& origin() const { return origin_; }
  const std::vector<GridOffset>& offsets() const { return offsets_; }
  // The rectangle the vertices span: it stops short of the area's far edges when the spacing
  // does not divide the area.
  Box Bounds() const {
    return {origin_, origin_ + Vec2((nx_ - 1) * spacing_, (ny_ - 1) * spacing_)};
  }
  // Number of directed edges whose two ends lie in the grid.
  std::int64_t EdgeCount() const;

  VertexId Id(int i, int j) const { return j * nx_ + i; }
  int I(VertexId v) const { return v % nx_; }
  int J(VertexId v) const { return v / nx_; }
  bool InGrid(int i, int j) const { return i >= 0 && j >= 0 && i < nx_ && j < ny_; }
  Vec2 Position(VertexId v) const {
    return {origin_.x() + I(v) * spacing_, origin_.y() + J(v) * spacing_};
  }
  // The vertex nearest to p (p inside the grid's rectangle).
  VertexId Nearest(const Vec2& p) const;
  // The neighbour of v along offsets()[k], or -1 outside the grid.
  VertexId Neighbour(VertexId v, int k) const {
    const int i = I(v) + offsets_[static_cast<std::size_t>(k)].di;
    const int j = J(v) + offsets_[static_cast<std::size_t>(k)].dj;
    return InGrid(i, j) ? Id(i, j) : -1;
  }

 private:
  GridGraph(Vec2 origin, double spacing, int nx, int ny, int sectors);

  Vec2 origin_;
  double spacing_;
  int nx_;
  int ny_;
  int sectors_;
  std::vector<GridOffset> offsets_;
};

}  // namespace zermelo::core
