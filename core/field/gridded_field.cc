#include "core/field/gridded_field.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include <Eigen/Eigenvalues>

namespace zermelo::core {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// The largest sum of |Catmull-Rom weights| on one axis (at the middle of a cell: 1/16 + 9/16 +
// 9/16 + 1/16), so bicubic overshoots the node values by at most this factor squared.
constexpr double kCatmullRomAbsSum = 1.25;

CurrentSample NaNSample() {
  return {Vec2(kNaN, kNaN), {kNaN, kNaN, kNaN, kNaN}};
}

bool StrictlyIncreasing(const std::vector<double>& values) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) return false;
    if (i > 0 && !(values[i] > values[i - 1])) return false;
  }
  return true;
}

// Catmull-Rom weights of nodes -1, 0, 1, 2 at fraction s, and their derivatives.
void CatmullRom(double s, std::array<double, 4>& w, std::array<double, 4>& dw) {
  const double s2 = s * s;
  const double s3 = s2 * s;
  w = {0.5 * (-s3 + 2.0 * s2 - s), 0.5 * (3.0 * s3 - 5.0 * s2 + 2.0),
       0.5 * (-3.0 * s3 + 4.0 * s2 + s), 0.5 * (s3 - s2)};
  dw = {0.5 * (-3.0 * s2 + 4.0 * s - 1.0), 0.5 * (9.0 * s2 - 10.0 * s),
        0.5 * (-9.0 * s2 + 8.0 * s + 1.0), 0.5 * (3.0 * s2 - 2.0 * s)};
}

// The spatial weights of one depth level: record offsets (floats) from the cell's (i, j) node and
// weights with their derivatives along the column (fx) and row (fy) fractions.
// Filled up to `count` on every call: left uninitialised, because zeroing its 0.5 KB on each
// current model call would cost more than the interpolation.
struct SpatialStencil {
  int count;  // NOLINT(cppcoreguidelines-pro-type-member-init): 0 means the level is dry here
  // Every node is water and the weights are the scheme's own (not renormalised around land): a
  // level whose same nodes are all water has the same stencil.
  bool plain;                    // NOLINT(cppcoreguidelines-pro-type-member-init)
  const std::ptrdiff_t* offset;  // NOLINT(cppcoreguidelines-pro-type-member-init): count of them
  std::array<double, 16> w;      // NOLINT(cppcoreguidelines-pro-type-member-init)
  std::array<double, 16> w_x;    // NOLINT(cppcoreguidelines-pro-type-member-init)
  std::array<double, 16> w_y;    // NOLINT(cppcoreguidelines-pro-type-member-init)
};

double Norm(float u, float v) {
  return std::hypot(static_cast<double>(u), static_cast<double>(v));
}

double SpectralNorm(const Eigen::Matrix2d& a) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(a.transpose() * a,
                                                              Eigen::EigenvaluesOnly);
  return std::sqrt(std::max(solver.eigenvalues().maxCoeff(), 0.0));
}

}  // namespace

std::string_view SpaceSchemeName(SpaceScheme scheme) {
  switch (scheme) {
    case SpaceScheme::kNearest:
      return "nearest";
    case SpaceScheme::kBilinear:
      return "bilinear";
    case SpaceScheme::kBicubic:
      return "bicubic";
  }
  return "unknown";
}

std::optional<SpaceScheme> ParseSpaceScheme(std::string_view name) {
  for (const SpaceScheme scheme :
       {SpaceScheme::kNearest, SpaceScheme::kBilinear, SpaceScheme::kBicubic}) {
    if (SpaceSchemeName(scheme) == name) return scheme;
  }
  return std::nullopt;
}

Result<GriddedCurrentField> GriddedCurrentField::Create(
    const std::shared_ptr<const ForecastData>& data, const LocalFrame& frame,
    const InterpolationOptions& options, const std::optional<Box>& area) {
  if (data == nullptr) return InvalidArgument("GriddedCurrentField: no forecast data");
  const ForecastData& d = *data;
  const std::string where = "forecast '" + d.path + "': ";
  if (!StrictlyIncreasing(d.lon_deg) || !StrictlyIncreasing(d.lat_deg)) {
    return InvalidArgument(where + "lon_deg and lat_deg must be finite and strictly increasing");
  }
  if (d.n_lat() > 0 && (d.lat_deg.front() <= -90.0 || d.lat_deg.back() >= 90.0)) {
    return InvalidArgument(where + "lat_deg must lie inside (-90, 90)");
  }
  const Arrays arrays{d.path,         d.n_lon(), d.n_lat(), &d.depth_m,
                      &d.time_unix_s, &d.u_mps,  &d.v_mps,  &d.water_mask};
  Result<GridLocator> locator = (d.n_lon() < 2 || d.n_lat() < 2)
                                    ? Result<GridLocator>(InvalidArgument("too small"))
                                    : GridLocator::ForRegular(d.lon_deg, d.lat_deg, frame, area);
  return Build(arrays, std::move(locator), frame, options);
}

Result<GriddedCurrentField> GriddedCurrentField::Create(
    const std::shared_ptr<const CurvilinearForecastData>& data, const LocalFrame& frame,
    const InterpolationOptions& options, const std::optional<Box>& area) {
  if (data == nullptr) return InvalidArgument("GriddedCurrentField: no forecast data");
  const CurvilinearForecastData& d = *data;
  const Arrays arrays{d.path,         d.n_x,    d.n_y,    &d.depth_m,
                      &d.time_unix_s, &d.u_mps, &d.v_mps, &d.water_mask};
  Result<GridLocator> locator =
      GridLocator::ForCurvilinear(d.n_x, d.n_y, d.lon_deg, d.lat_deg, frame, area);
  return Build(arrays, std::move(locator), frame, options);
}

Result<GriddedCurrentField> GriddedCurrentField::Build(const Arrays& arrays,
                                                       Result<GridLocator> locator,
                                                       const LocalFrame& frame,
                                                       const InterpolationOptions& options) {
  const std::string where = "forecast '" + arrays.path + "': ";
  if (arrays.n_x < 2 || arrays.n_y < 2) {
    return InvalidArgument(where + "needs at least 2 x 2 grid cells");
  }
  if (arrays.depth_m->empty() || arrays.time_unix_s->empty()) {
    return InvalidArgument(where + "needs at least one depth and one time");
  }
  if (!StrictlyIncreasing(*arrays.depth_m) || !StrictlyIncreasing(*arrays.time_unix_s)) {
    return InvalidArgument(where + "depth and time axes must be finite and strictly increasing");
  }
  const std::size_t cells = arrays.n_x * arrays.n_y * arrays.depth_m->size();
  const std::size_t values = cells * arrays.time_unix_s->size();
  if (arrays.u->size() != values || arrays.v->size() != values || arrays.mask->size() != cells) {
    return InvalidArgument(where + "u_mps, v_mps or water_mask do not match the axes");
  }
  if (!locator.ok()) return InvalidArgument(where + locator.status().message());
  return GriddedCurrentField(arrays, std::move(locator).value(), frame, options);
}

GriddedCurrentField::GriddedCurrentField(const Arrays& arrays, GridLocator locator,
                                         const LocalFrame& frame,
                                         const InterpolationOptions& options)
    : path_(arrays.path),
      n_x_(arrays.n_x),
      n_y_(arrays.n_y),
      frame_(frame),
      locator_(std::move(locator)),
      options_(options),
      depth_(*arrays.depth_m),
      time_(*arrays.time_unix_s) {
  options_.depth = EffectiveScheme(options.depth, depth_.size());
  options_.time = EffectiveScheme(options.time, time_.size());
  time_breaks_ = time_.values();
  if (options_.time == AxisScheme::kNearest) {
    // Nearest jumps halfway between two steps; the steps themselves are smooth points.
    time_breaks_.resize(time_.size() - 1);
    for (std::size_t i = 0; i + 1 < time_.size(); ++i) {
      time_breaks_[i] = 0.5 * (time_.values()[i] + time_.values()[i + 1]);
    }
  }
  // The nodes the locator can reach, plus the bicubic stencil's reach and one node of slack:
  // with kWindowMargin >= 3 a window cell has the same stencil as the grid's cell.
  constexpr double kWindowMargin = 3.0;
  const Box reach = locator_.IndexBox();
  GridWindow window{0, 0, n_x_, n_y_};
  if (reach.max.x() >= reach.min.x() && reach.max.y() >= reach.min.y()) {
    const auto first = [](double lo) {
      return static_cast<std::size_t>(std::max(std::floor(lo) - kWindowMargin, 0.0));
    };
    const auto last = [](double hi, std::size_t n) {
      return std::min(static_cast<std::size_t>(std::ceil(hi) + kWindowMargin), n - 1);
    };
    window.x0 = first(reach.min.x());
    window.y0 = first(reach.min.y());
    window.n_x = last(reach.max.x(), n_x_) - window.x0 + 1;
    window.n_y = last(reach.max.y(), n_y_) - window.y0 + 1;
  }
  const VelocitySource source{n_x_,
                              n_y_,
                              arrays.depth_m,
                              arrays.time_unix_s,
                              arrays.u->data(),
                              arrays.v->data(),
                              arrays.mask->data()};
  records_ = VelocityRecords(source, window, options_.depth, options_.time);
  window_origin_ = Vec2(static_cast<double>(window.x0), static_cast<double>(window.y0));
  last_cell_x_ = static_cast<std::int64_t>(window.n_x - 2);
  last_cell_y_ = static_cast<std::int64_t>(window.n_y - 2);
  const auto nx = static_cast<std::ptrdiff_t>(window.n_x);
  const auto node_stride = static_cast<std::ptrdiff_t>(records_.node_stride());
  offsets_.corners = {0, node_stride, nx * node_stride, (nx + 1) * node_stride};
  for (std::ptrdiff_t b = 0; b < 4; ++b) {
    for (std::ptrdiff_t a = 0; a < 4; ++a) {
      offsets_.bicubic[static_cast<std::size_t>(b * 4 + a)] = ((b - 1) * nx + a - 1) * node_stride;
    }
  }
}

namespace {

// Fills `st` with the weights of one level at window cell (i, j), fractions (sx, sy): the 16
// nodes of the bicubic stencil where they are all water, else the cell's 4 corners, with zero
// weight on land corners (whose records hold zeros), or for nearest the one nearest water corner.
// `mask` is the level's mask at node (i, j); `bicubic_fits` says the 4 x 4 stencil lies in the
// window; `corners` (4) and `bicubic` (16) are the field's record offsets from node (i, j).
template <bool kWithGradient>
void SpatialWeights(SpaceScheme space, const std::uint8_t* mask, std::ptrdiff_t mask_col,
                    std::ptrdiff_t mask_row, const std::ptrdiff_t* corners,
                    const std::ptrdiff_t* bicubic, bool bicubic_fits, double sx, double sy,
                    SpatialStencil& st) {
  if (space == SpaceScheme::kBicubic && bicubic_fits) {
    bool all_water = true;
    for (std::ptrdiff_t b = -1; b <= 2 && all_water; ++b) {
      for (std::ptrdiff_t a = -1; a <= 2; ++a) {
        if (mask[b * mask_row + a * mask_col] == 0) {
          all_water = false;
          break;
        }
      }
    }
    if (all_water) {
      std::array<double, 4> wx{};
      std::array<double, 4> dwx{};
      std::array<double, 4> wy{};
      std::array<double, 4> dwy{};
      CatmullRom(sx, wx, dwx);
      CatmullRom(sy, wy, dwy);
      st.count = 16;
      st.plain = true;
      st.offset = bicubic;
      for (std::size_t b = 0; b < 4; ++b) {
        for (std::size_t a = 0; a < 4; ++a) {
          st.w[b * 4 + a] = wx[a] * wy[b];
          st.w_x[b * 4 + a] = dwx[a] * wy[b];
          st.w_y[b * 4 + a] = wx[a] * dwy[b];
        }
      }
      return;
    }
  }
  // Corners 0 = (i, j), 1 = (i + 1, j), 2 = (i, j + 1), 3 = (i + 1, j + 1).
  st.count = 4;
  st.plain = false;
  st.offset = corners;
  const std::array<bool, 4> water = {mask[0] != 0, mask[mask_col] != 0, mask[mask_row] != 0,
                                     mask[mask_row + mask_col] != 0};
  const std::array<double, 4> w = {(1.0 - sx) * (1.0 - sy), sx * (1.0 - sy), (1.0 - sx) * sy,
                                   sx * sy};
  if (space == SpaceScheme::kNearest) {
    // The nearest water corner of the cell, constant across its part of the cell.
    const std::array<double, 4> cx = {0.0, 1.0, 0.0, 1.0};
    const std::array<double, 4> cy = {0.0, 0.0, 1.0, 1.0};
    double best = std::numeric_limits<double>::infinity();
    std::size_t nearest = 4;
    for (std::size_t c = 0; c < 4; ++c) {
      const double d2 = (sx - cx[c]) * (sx - cx[c]) + (sy - cy[c]) * (sy - cy[c]);
      if (water[c] && d2 < best) {
        best = d2;
        nearest = c;
      }
    }
    if (nearest == 4) {
      st.count = 0;
      return;
    }
    st.count = 1;
    st.offset = corners + nearest;
    st.w[0] = 1.0;
    st.w_x[0] = 0.0;
    st.w_y[0] = 0.0;
    return;
  }
  const std::array<double, 4> w_x = {-(1.0 - sy), 1.0 - sy, -sy, sy};
  const std::array<double, 4> w_y = {-(1.0 - sx), -sx, 1.0 - sx, sx};
  if (water[0] && water[1] && water[2] && water[3]) {
    // Open water, the common case: plain bilinear weights.
    st.plain = true;
    for (std::size_t c = 0; c < 4; ++c) {
      st.w[c] = w[c];
      if constexpr (kWithGradient) {
        st.w_x[c] = w_x[c];
        st.w_y[c] = w_y[c];
      }
    }
    return;
  }
  double sum = 0.0;
  double sum_x = 0.0;
  double sum_y = 0.0;
  for (std::size_t c = 0; c < 4; ++c) {
    if (!water[c]) continue;
    sum += w[c];
    sum_x += w_x[c];
    sum_y += w_y[c];
  }
  // sum == 0: the point lies on an edge or node whose water corners have no weight.
  if (!(sum > 0.0)) {
    st.count = 0;
    return;
  }
  const double inv_sum = 1.0 / sum;
  for (std::size_t c = 0; c < 4; ++c) {
    st.w[c] = water[c] ? w[c] * inv_sum : 0.0;
    if constexpr (kWithGradient) {
      // d/df (w / S) = (w' - (w / S) S') / S.
      st.w_x[c] = water[c] ? (w_x[c] - st.w[c] * sum_x) * inv_sum : 0.0;
      st.w_y[c] = water[c] ? (w_y[c] - st.w[c] * sum_y) * inv_sum : 0.0;
    }
  }
}

// Whether the nodes of a plain stencil built at a level are all water at the level whose mask
// at node (i, j) is `mask` (the same layout as SpatialWeights').
bool AllWater(const SpatialStencil& st, const std::uint8_t* mask, std::ptrdiff_t mask_col,
              std::ptrdiff_t mask_row) {
  const std::ptrdiff_t first = st.count == 16 ? -1 : 0;
  const std::ptrdiff_t last = st.count == 16 ? 2 : 1;
  for (std::ptrdiff_t b = first; b <= last; ++b) {
    for (std::ptrdiff_t a = first; a <= last; ++a) {
      if (mask[b * mask_row + a * mask_col] == 0) return false;
    }
  }
  return true;
}

}  // namespace

template <bool kWithGradient>
CurrentSample GriddedCurrentField::Sample(const Vec2& p, double depth_m, double t) const {
  // The record layout as constants, so that the blend reads only the floats it needs.
  const bool time_slopes = records_.time_slope_at() != 0;
  const bool depth_slopes = records_.depth_slope_at() != 0;
  if (time_slopes) {
    return depth_slopes ? Sample<kWithGradient, true, true>(p, depth_m, t)
                        : Sample<kWithGradient, true, false>(p, depth_m, t);
  }
  return depth_slopes ? Sample<kWithGradient, false, true>(p, depth_m, t)
                      : Sample<kWithGradient, false, false>(p, depth_m, t);
}

template <bool kWithGradient, bool kTimeSlopes, bool kDepthSlopes>
[[gnu::flatten]] CurrentSample GriddedCurrentField::Sample(const Vec2& p, double depth_m,
                                                           double t) const {
  GridLocation loc;
  if (!locator_.Locate(p, kWithGradient, loc)) return NaNSample();
  if (!(t >= time_.front() && t <= time_.back())) return NaNSample();
  const AxisStencil ts = time_.Stencil(t, options_.time);
  // A surface-only file has one level: the default stencil, without locating depth_m.
  AxisStencil zs =
      depth_.size() == 1
          ? AxisStencil{}
          : depth_.Stencil(std::clamp(depth_m, depth_.front(), depth_.back()), options_.depth);
  // On a level (the surface query of a file whose first level is the shallowest depth, clamped
  // to it) the second level has no weight, value or slope: blend one.
  if (zs.count == 2 && zs.linear_weight[1] == 0.0) zs.count = 1;
  const GridWindow& window = records_.window();
  // The cell in the window (which holds every located index, see the constructor).
  const CellSplit cell_x = SplitCell(std::max(loc.fx - window_origin_.x(), 0.0), last_cell_x_);
  const CellSplit cell_y = SplitCell(std::max(loc.fy - window_origin_.y(), 0.0), last_cell_y_);
  const std::size_t i = cell_x.i;
  const std::size_t j = cell_y.i;
  const double sx = cell_x.fraction;
  const double sy = cell_y.fraction;
  const auto mask_col = static_cast<std::ptrdiff_t>(records_.n_depth());
  const auto mask_row = static_cast<std::ptrdiff_t>(window.n_x) * mask_col;
  const bool bicubic_fits = options_.space == SpaceScheme::kBicubic && i >= 1 &&
                            i + 2 < window.n_x && j >= 1 && j + 2 < window.n_y;
  const auto spatial = [&](std::size_t level, SpatialStencil& st) {
    SpatialWeights<kWithGradient>(options_.space, records_.MaskAt(i, j, level), mask_col, mask_row,
                                  offsets_.corners.data(), offsets_.bicubic.data(), bicubic_fits,
                                  sx, sy, st);
  };

  // The depth levels in use, with their value, slope and linear weights.
  struct Level {
    std::size_t k;
    double value_weight;
    double slope_weight;
    double linear_weight;
    const SpatialStencil* stencil;
  };
  std::array<SpatialStencil, 2> stencils;  // NOLINT(cppcoreguidelines-pro-type-member-init)
  std::array<Level, 2> levels;  // NOLINT(cppcoreguidelines-pro-type-member-init): set below
  std::size_t first_level = 0;
  std::size_t n_levels = 1;
  levels[0] = {zs.first, zs.value_weight[0], zs.slope_weight[0], zs.linear_weight[0],
               stencils.data()};
  spatial(zs.first, stencils[0]);
  const auto whole_weight = [](Level& level) {
    level.value_weight = 1.0;
    level.slope_weight = 0.0;
    level.linear_weight = 1.0;
  };
  if (zs.count == 2) {
    levels[1] = {zs.first + 1, zs.value_weight[1], zs.slope_weight[1], zs.linear_weight[1],
                 stencils.data()};
    // Open water at both levels (the usual case away from the coast and the sea floor): the
    // second level has the first one's weights. (A bilinear fall-back of bicubic is not reused:
    // the second level might have all 16 nodes.)
    const bool same_shape = stencils[0].count == 16 || !bicubic_fits;
    if (!stencils[0].plain || !same_shape ||
        !AllWater(stencils[0], records_.MaskAt(i, j, zs.first + 1), mask_col, mask_row)) {
      spatial(zs.first + 1, stencils[1]);
      levels[1].stencil = &stencils[1];
    }
    const bool dry0 = levels[0].stencil->count == 0;
    const bool dry1 = levels[1].stencil->count == 0;
    if (dry0 && (dry1 || levels[0].linear_weight > 0.0)) return NaNSample();
    if (dry0) {
      first_level = 1;  // exactly on the lower level
      whole_weight(levels[1]);
    } else if (dry1) {
      whole_weight(levels[0]);  // below the sea floor: the upper level takes the whole weight
    } else {
      n_levels = 2;
    }
  } else if (levels[0].stencil->count == 0) {
    return NaNSample();
  }

  // Which floats of a record hold the slopes; the dispatch in Sample makes these constants.
  constexpr std::size_t kTimeSlopeAt = 2;
  constexpr std::size_t kDepthSlopeAt = kTimeSlopes ? 4 : 2;
  constexpr std::size_t kStride = 2 + (kTimeSlopes ? 2 : 0) + (kDepthSlopes ? 2 : 0);
  // The second time step's record, or the first again when time is nearest.
  const std::size_t next = ts.count == 2 ? kStride : 0;
  const float* cell = records_.At(i, j, 0, ts.first);
  // (u, v) pairs as 2-vectors: one conversion and one multiply-add for both components.
  const auto pair = [](const float* record) {
    return Eigen::Map<const Eigen::Vector2f>(record).cast<double>();
  };
  Vec2 east_north = Vec2::Zero();
  Vec2 d_fx = Vec2::Zero();  // along the column fraction
  Vec2 d_fy = Vec2::Zero();
  for (std::size_t l = first_level; l < first_level + n_levels; ++l) {
    const Level& level = levels[l];
    // The weights of the two records' values, depth slopes and time slopes.
    const double a0 = ts.value_weight[0] * level.value_weight;
    const double a1 = ts.value_weight[1] * level.value_weight;
    const double b0 = ts.value_weight[0] * level.slope_weight;
    const double b1 = ts.value_weight[1] * level.slope_weight;
    const double c0 = ts.slope_weight[0] * level.linear_weight;
    const double c1 = ts.slope_weight[1] * level.linear_weight;
    const float* series = cell + level.k * records_.level_stride();
    const SpatialStencil& st = *level.stencil;
    for (int c = 0; c < st.count; ++c) {
      const auto uc = static_cast<std::size_t>(c);
      const float* r0 = series + st.offset[uc];
      const float* r1 = r0 + next;
      Vec2 node = a0 * pair(r0) + a1 * pair(r1);
      if constexpr (kTimeSlopes) {
        node += c0 * pair(r0 + kTimeSlopeAt) + c1 * pair(r1 + kTimeSlopeAt);
      }
      if constexpr (kDepthSlopes) {
        node += b0 * pair(r0 + kDepthSlopeAt) + b1 * pair(r1 + kDepthSlopeAt);
      }
      east_north += st.w[uc] * node;
      if constexpr (kWithGradient) {
        d_fx += st.w_x[uc] * node;
        d_fy += st.w_y[uc] * node;
      }
    }
  }
  CurrentSample out;
  out.velocity = loc.to_local * east_north;
  if constexpr (kWithGradient) {
    // d(east, north) / d(x, y) by the chain rule through the index, then the product rule with
    // the velocity matrix.
    Eigen::Matrix2d d_index;
    d_index.col(0) = d_fx;
    d_index.col(1) = d_fy;
    const Eigen::Matrix2d d_en = d_index * loc.index_jacobian;
    const Vec2 d_x = loc.to_local_x * east_north + loc.to_local * d_en.col(0);
    const Vec2 d_y = loc.to_local_y * east_north + loc.to_local * d_en.col(1);
    out.gradient = {d_x.x(), d_y.x(), d_x.y(), d_y.y()};
  }
  return out;
}

Vec2 GriddedCurrentField::Velocity(const Vec2& p, double depth_m, double t) const {
  return Sample<false>(p, depth_m, t).velocity;
}

CurrentSample GriddedCurrentField::VelocityAndGradient(const Vec2& p, double depth_m,
                                                       double t) const {
  return Sample<true>(p, depth_m, t);
}

bool GriddedCurrentField::IsWaterNode(std::size_t level, std::size_t x, std::size_t y) const {
  const GridWindow& window = records_.window();
  if (x < window.x0 || y < window.y0) return false;
  x -= window.x0;
  y -= window.y0;
  return x < window.n_x && y < window.n_y && records_.IsWater(level, x, y);
}

bool GriddedCurrentField::LocateIndex(const Vec2& p, double& fx, double& fy) const {
  GridLocation loc;
  if (!locator_.Locate(p, false, loc)) return false;
  fx = loc.fx;
  fy = loc.fy;
  return true;
}

void GriddedCurrentField::SpaceBreaks(const Vec2& a, const Vec2& b,
                                      std::vector<double>& fractions) const {
  fractions.clear();
  GridLocation at_a;
  GridLocation at_b;
  if (!locator_.Locate(a, false, at_a) || !locator_.Locate(b, false, at_b)) return;
  // Nearest jumps halfway between nodes; the interpolating schemes bend on the node lines.
  const double offset = options_.space == SpaceScheme::kNearest ? 0.5 : 0.0;
  // The index is a smooth, nearly linear function of position along a straight line: a linear
  // guess between the ends, corrected once with the index where the guess lands.
  const auto add_crossings = [&](double from, double to, double GridLocation::*index) {
    const double span = to - from;
    if (!(std::abs(span) > 0.0)) return;
    const double lo = std::min(from, to);
    const double hi = std::max(from, to);
    const auto first = static_cast<std::int64_t>(std::ceil(lo - offset));
    for (std::int64_t k = first; static_cast<double>(k) + offset < hi; ++k) {
      const double line = static_cast<double>(k) + offset;
      double f = (line - from) / span;
      GridLocation at_f;
      if (locator_.Locate(a + f * (b - a), false, at_f)) f += (line - at_f.*index) / span;
      if (f > 0.0 && f < 1.0) fractions.push_back(f);
    }
  };
  add_crossings(at_a.fx, at_b.fx, &GridLocation::fx);
  add_crossings(at_a.fy, at_b.fy, &GridLocation::fy);
  std::sort(fractions.begin(), fractions.end());
}

bool GriddedCurrentField::IsWater(const Vec2& p, double depth_m) const {
  double fx = 0.0;
  double fy = 0.0;
  if (!LocateIndex(p, fx, fy)) return false;
  const auto x = static_cast<std::size_t>(std::lround(fx));
  const auto y = static_cast<std::size_t>(std::lround(fy));
  return IsWaterNode(NearestLevel(std::clamp(depth_m, depth_.front(), depth_.back())), x, y);
}

double GriddedCurrentField::SpeedBound(const Box& area, const TimeWindow& window) const {
  // The index box and the largest velocity-matrix norm over the area, sampled at the lattice
  // spacing (the lattice blend is linear between its nodes, so this sees every node's value).
  double fx_min = std::numeric_limits<double>::infinity();
  double fx_max = -fx_min;
  double fy_min = fx_min;
  double fy_max = -fx_min;
  double matrix_norm = 0.0;
  const Box box{area.min.cwiseMax(Domain().min), area.max.cwiseMin(Domain().max)};
  const Vec2 size = box.max - box.min;
  const double step = locator_.spacing();
  const auto nx = static_cast<int>(std::ceil(std::max(size.x(), 0.0) / step)) + 1;
  const auto ny = static_cast<int>(std::ceil(std::max(size.y(), 0.0) / step)) + 1;
  for (int b = 0; b <= ny; ++b) {
    for (int a = 0; a <= nx; ++a) {
      const Vec2 p(std::min(box.min.x() + a * step, box.max.x()),
                   std::min(box.min.y() + b * step, box.max.y()));
      GridLocation loc;
      if (!locator_.Locate(p, false, loc)) continue;
      fx_min = std::min(fx_min, loc.fx);
      fx_max = std::max(fx_max, loc.fx);
      fy_min = std::min(fy_min, loc.fy);
      fy_max = std::max(fy_max, loc.fy);
      matrix_norm = std::max(matrix_norm, SpectralNorm(loc.to_local));
    }
  }
  if (!(fx_max >= fx_min)) return 0.0;  // the area holds no located point
  // Window nodes within two cells of the located indices (the bicubic stencil's reach).
  const GridWindow& grid = records_.window();
  const auto widen = [](double lo, double hi, std::size_t origin, std::size_t n) {
    const double first = std::max(std::floor(lo) - 2.0 - static_cast<double>(origin), 0.0);
    const double last = std::ceil(hi) + 2.0 - static_cast<double>(origin);
    return std::pair<std::size_t, std::size_t>(
        static_cast<std::size_t>(first),
        std::min(static_cast<std::size_t>(std::max(last, 0.0)), n - 1));
  };
  const auto [x0, x1] = widen(fx_min, fx_max, grid.x0, grid.n_x);
  const auto [y0, y1] = widen(fy_min, fy_max, grid.y0, grid.n_y);
  std::size_t n0 = 0;
  std::size_t n1 = 0;
  double fraction = 0.0;
  time_.Locate(std::clamp(std::min(window.begin, window.end), time_.front(), time_.back()), n0,
               fraction);
  time_.Locate(std::clamp(std::max(window.begin, window.end), time_.front(), time_.back()), n1,
               fraction);
  n1 = std::min(n1 + 1, time_.size() - 1);

  const std::size_t time_slope_at = records_.time_slope_at();
  const std::size_t depth_slope_at = records_.depth_slope_at();
  double max_speed = 0.0;
  double max_time_term = 0.0;
  double max_depth_term = 0.0;
  for (std::size_t y = y0; y <= y1; ++y) {
    for (std::size_t x = x0; x <= x1; ++x) {
      for (std::size_t k = 0; k < depth_.size(); ++k) {
        if (!records_.IsWater(k, x, y)) continue;
        for (std::size_t n = n0; n <= n1; ++n) {
          const float* record = records_.At(x, y, k, n);
          max_speed = std::max(max_speed, Norm(record[0], record[1]));
          // A cubic Hermite cell exceeds its end values by at most width / 4 times the larger
          // end slope.
          if (time_slope_at != 0) {
            max_time_term =
                std::max(max_time_term, 0.25 * time_.WidestCellAt(n) *
                                            Norm(record[time_slope_at], record[time_slope_at + 1]));
          }
          if (depth_slope_at != 0) {
            max_depth_term = std::max(max_depth_term,
                                      0.25 * depth_.WidestCellAt(k) *
                                          Norm(record[depth_slope_at], record[depth_slope_at + 1]));
          }
        }
      }
    }
  }
  const double space_factor =
      options_.space == SpaceScheme::kBicubic ? kCatmullRomAbsSum * kCatmullRomAbsSum : 1.0;
  return (max_speed + max_time_term + max_depth_term) * space_factor * matrix_norm;
}

std::size_t GriddedCurrentField::BytesHeld() const {
  return locator_.BytesHeld() + records_.BytesHeld() + path_.capacity();
}

}  // namespace zermelo::core
