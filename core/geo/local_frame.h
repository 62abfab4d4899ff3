// LocalFrame: WGS84 longitude/latitude <-> planar metres (x east, y north) around a mission
// centre, on the azimuthal equidistant projection (GeographicLib, WGS84 ellipsoid).
//
// Distances and azimuths from the centre are exact (geodesic); between two other points the
// planar distance is within about (r / R)^2 / 6 of the geodesic one (r the distance from the
// centre, R the Earth's radius): 2.6e-4 relative at r = 250 km. x is exactly east and y north at
// the centre only; away from it the local axes turn by the meridian convergence (about
// dlon * sin(lat)). Valid for latitudes inside (-90, 90) and points less than a quarter of the
// globe from the centre. The frame is an immutable value; every method is const and safe to call
// from many threads at once.
#pragma once

#include <Eigen/Core>

#include "core/common/vec2.h"

namespace zermelo::core {

// A WGS84 position in decimal degrees, longitude first.
struct LonLat {
  double lon_deg = 0.0;
  double lat_deg = 0.0;
};

// A position and the derivative of (lon_deg, lat_deg) with respect to local (x, y) metres there:
// jacobian_deg_per_m(0, c) is d lon_deg / d (x, y)[c], jacobian_deg_per_m(1, c) d lat_deg / ....
struct GeographicWithJacobian {
  LonLat lon_lat;
  Eigen::Matrix2d jacobian_deg_per_m = Eigen::Matrix2d::Identity();
};

class LocalFrame {
 public:
  // The centre must have lat_deg in (-90, 90) (asserted); lon_deg is taken modulo 360.
  explicit LocalFrame(LonLat centre);

  const LonLat& centre() const { return centre_; }

  // Metres east (x) and north (y) of the centre on the projection.
  Vec2 ToLocal(const LonLat& p) const;
  // The inverse of ToLocal; lon_deg in [-180, 180].
  LonLat ToGeographic(const Vec2& p) const;
  // ToGeographic plus the exact Jacobian of the inverse projection at p, at the cost of one
  // ToGeographic call (for the chain rule from degrees to local metres).
  GeographicWithJacobian ToGeographicWithJacobian(const Vec2& p) const;

 private:
  LonLat centre_;
};

// Metres per degree of longitude (east) and of latitude (north) on the WGS84 ellipsoid at
// `lat_deg`: N cos(lat) pi / 180 and M pi / 180 (prime-vertical and meridional radii).
Vec2 MetresPerDegree(double lat_deg);

}  // namespace zermelo::core
