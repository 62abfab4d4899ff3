#include "core/mission/sample_currents.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>
#include <variant>

#include "core/common/format.h"
#include "core/field/grid_locator.h"
#include "core/geo/local_frame.h"

namespace zermelo::core {
namespace {

std::string PointName(std::size_t k) {
  return "points[" + std::to_string(k) + "]";
}

Status CheckPoints(const std::vector<Vec2>& points, bool geographic) {
  if (points.size() > kMaxSamplePoints) {
    return InvalidArgument("points: at most " + std::to_string(kMaxSamplePoints) + " (got " +
                           std::to_string(points.size()) + ")");
  }
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Vec2& p = points[k];
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) {
      return InvalidArgument(PointName(k) + ": must be finite");
    }
    if (geographic && !(p.y() > -90.0 && p.y() < 90.0)) {
      return InvalidArgument(PointName(k) + ": latitude must be inside (-90, 90) (got " +
                             FormatNumber(p.y()) + ")");
    }
  }
  return OkStatus();
}

CurrentAtPoint ToSample(const Vec2& velocity) {
  if (!std::isfinite(velocity.x()) || !std::isfinite(velocity.y())) return {};
  return {true, velocity.x(), velocity.y()};
}

Result<std::vector<CurrentAtPoint>> SampleAnalytic(const AnalyticSource& source,
                                                   const std::vector<Vec2>& points, double time) {
  if (!source.field) return InvalidArgument("source: the analytic field is missing");
  std::vector<CurrentAtPoint> samples;
  samples.reserve(points.size());
  const Box domain = source.field->Domain();
  for (const Vec2& p : points) {
    const bool blocked = source.obstacles && source.obstacles->PointBlocked(p);
    samples.push_back(domain.Contains(p) && !blocked
                          ? ToSample(source.field->Velocity(p, 0.0, time))
                          : CurrentAtPoint{});
  }
  return samples;
}

Result<std::vector<CurrentAtPoint>> SampleForecast(const ForecastSource& source,
                                                   const std::vector<Vec2>& points, double time,
                                                   double depth_m) {
  double west = points.front().x();
  double east = west;
  double south = points.front().y();
  double north = south;
  for (const Vec2& p : points) {
    west = std::min(west, p.x());
    east = std::max(east, p.x());
    south = std::min(south, p.y());
    north = std::max(north, p.y());
  }
  const LocalFrame frame(LonLat{0.5 * (west + east), 0.5 * (south + north)});
  Box area{Vec2::Constant(std::numeric_limits<double>::infinity()),
           Vec2::Constant(-std::numeric_limits<double>::infinity())};
  std::vector<Vec2> local;
  local.reserve(points.size());
  for (const Vec2& p : points) {
    local.push_back(frame.ToLocal(LonLat{p.x(), p.y()}));
    area.min = area.min.cwiseMin(local.back());
    area.max = area.max.cwiseMax(local.back());
  }
  // A margin of a few cells so that every point's interpolation stencil is inside the field.
  constexpr double kMarginM = 20000.0;
  area.min -= Vec2::Constant(kMarginM);
  area.max += Vec2::Constant(kMarginM);
  Result<GriddedCurrentField> field = std::visit(
      [&](const auto& data) -> Result<GriddedCurrentField> {
        return GriddedCurrentField::Create(data, frame, source.interpolation, area);
      },
      source.grid);
  // Points with no water of the grid near them are samples with valid = false, like a point
  // on land, not a failed call: a map's corner may lie off the forecast.
  if (!field.ok() && field.status().message().find(kNoOverlapReason) != std::string::npos) {
    return std::vector<CurrentAtPoint>(points.size());
  }
  if (!field.ok()) return field.status();
  std::vector<CurrentAtPoint> samples;
  samples.reserve(points.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Vec2 v = field->Velocity(local[k], depth_m, time);
    if (!std::isfinite(v.x()) || !std::isfinite(v.y())) {
      samples.emplace_back();
      continue;
    }
    // Local axes turn by the meridian convergence away from the frame's centre: back to east and
    // north through the projection's Jacobian (degrees per metre) and metres per degree.
    const GeographicWithJacobian g = frame.ToGeographicWithJacobian(local[k]);
    const Eigen::Vector2d deg_per_s = g.jacobian_deg_per_m * v;
    const Vec2 m_per_deg = MetresPerDegree(g.lon_lat.lat_deg);
    samples.push_back({true, deg_per_s.x() * m_per_deg.x(), deg_per_s.y() * m_per_deg.y()});
  }
  return samples;
}

}  // namespace

Result<std::vector<CurrentAtPoint>> SampleCurrents(const MissionSource& source,
                                                   const std::vector<Vec2>& points, double time,
                                                   double depth_m) {
  const bool geographic = std::holds_alternative<ForecastSource>(source);
  if (Status s = CheckPoints(points, geographic); !s.ok()) return s;
  if (!std::isfinite(time)) return InvalidArgument("time: must be finite");
  if (!std::isfinite(depth_m) || depth_m < 0.0) {
    return InvalidArgument("depth_m: must be finite and >= 0 (got " + FormatNumber(depth_m) + ")");
  }
  if (points.empty()) return std::vector<CurrentAtPoint>{};
  if (const auto* analytic = std::get_if<AnalyticSource>(&source)) {
    return SampleAnalytic(*analytic, points, time);
  }
  return SampleForecast(std::get<ForecastSource>(source), points, time, depth_m);
}

}  // namespace zermelo::core
