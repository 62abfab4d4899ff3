#include "core/geo/local_frame.h"

#include <cassert>
#include <cmath>
#include <numbers>

#include <GeographicLib/AzimuthalEquidistant.hpp>
#include <GeographicLib/Geodesic.hpp>

namespace zermelo::core {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

// One immutable projection object shared by all frames: its const methods are thread-safe, and
// the centre is passed per call, so frames stay plain values.
const GeographicLib::AzimuthalEquidistant& Projection() {
  static const GeographicLib::AzimuthalEquidistant kProjection(GeographicLib::Geodesic::WGS84());
  return kProjection;
}

}  // namespace

LocalFrame::LocalFrame(LonLat centre) : centre_(centre) {
  assert(centre_.lat_deg > -90.0 && centre_.lat_deg < 90.0 && "centre latitude out of range");
}

Vec2 LocalFrame::ToLocal(const LonLat& p) const {
  double x = 0.0;
  double y = 0.0;
  Projection().Forward(centre_.lat_deg, centre_.lon_deg, p.lat_deg, p.lon_deg, x, y);
  return {x, y};
}

LonLat LocalFrame::ToGeographic(const Vec2& p) const {
  LonLat out;
  Projection().Reverse(centre_.lat_deg, centre_.lon_deg, p.x(), p.y(), out.lat_deg, out.lon_deg);
  return out;
}

GeographicWithJacobian LocalFrame::ToGeographicWithJacobian(const Vec2& p) const {
  GeographicWithJacobian out;
  double azi_deg = 0.0;  // azimuth of the geodesic from the centre, at p, clockwise from north
  double rk = 1.0;       // ground metres per projection metre across the radial direction
  Projection().Reverse(centre_.lat_deg, centre_.lon_deg, p.x(), p.y(), out.lon_lat.lat_deg,
                       out.lon_lat.lon_deg, azi_deg, rk);
  // A projection step splits into a radial part dr (scale 1, along the geodesic, heading azi on
  // the ground) and a tangential part ds (scale rk, heading azi + 90 deg). At the centre
  // atan2(0, 0) = 0 and Reverse returns azi 0, rk 1: the identity, as it should be.
  const double alpha = std::atan2(p.x(), p.y());  // azimuth in the plane
  const double sin_a = std::sin(alpha);
  const double cos_a = std::cos(alpha);
  const double sin_z = std::sin(azi_deg * kDegToRad);
  const double cos_z = std::cos(azi_deg * kDegToRad);
  // Ground (east, north) metres per projection (x, y) metre.
  Eigen::Matrix2d ground;
  ground(0, 0) = sin_a * sin_z + rk * cos_a * cos_z;
  ground(0, 1) = cos_a * sin_z - rk * sin_a * cos_z;
  ground(1, 0) = sin_a * cos_z - rk * cos_a * sin_z;
  ground(1, 1) = cos_a * cos_z + rk * sin_a * sin_z;
  const Vec2 metres_per_deg = MetresPerDegree(out.lon_lat.lat_deg);
  out.jacobian_deg_per_m.row(0) = ground.row(0) / metres_per_deg.x();
  out.jacobian_deg_per_m.row(1) = ground.row(1) / metres_per_deg.y();
  return out;
}

Vec2 MetresPerDegree(double lat_deg) {
  const GeographicLib::Geodesic& wgs84 = GeographicLib::Geodesic::WGS84();
  const double a = wgs84.EquatorialRadius();
  const double f = wgs84.Flattening();
  const double e2 = f * (2.0 - f);
  const double sin_lat = std::sin(lat_deg * kDegToRad);
  const double w2 = 1.0 - e2 * sin_lat * sin_lat;
  const double w = std::sqrt(w2);
  const double prime_vertical = a / w;                  // N
  const double meridional = a * (1.0 - e2) / (w2 * w);  // M
  return {prime_vertical * std::cos(lat_deg * kDegToRad) * kDegToRad, meridional * kDegToRad};
}

}  // namespace zermelo::core
