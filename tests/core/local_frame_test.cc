#include "core/geo/local_frame.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

#include <GeographicLib/Geodesic.hpp>
#include <gtest/gtest.h>

namespace zermelo::core {
namespace {

double GeodesicDistance(const LonLat& a, const LonLat& b) {
  double s12 = 0.0;
  GeographicLib::Geodesic::WGS84().Inverse(a.lat_deg, a.lon_deg, b.lat_deg, b.lon_deg, s12);
  return s12;
}

// Points on rings of 50..250 km around the centre, every 30 degrees of azimuth.
std::vector<Vec2> RingPoints() {
  std::vector<Vec2> points;
  for (double r_m : {50e3, 150e3, 250e3}) {
    for (int a = 0; a < 12; ++a) {
      const double azimuth = a * 30.0 * std::numbers::pi / 180.0;
      points.emplace_back(r_m * std::sin(azimuth), r_m * std::cos(azimuth));
    }
  }
  return points;
}

class LocalFrameTest : public testing::TestWithParam<double> {};

TEST_P(LocalFrameTest, RoundTripsToTwoNanometres) {
  const LocalFrame frame({-125.0, GetParam()});
  double worst_m = 0.0;
  for (const Vec2& p : RingPoints()) {
    const Vec2 back = frame.ToLocal(frame.ToGeographic(p));
    worst_m = std::max(worst_m, (back - p).norm());
  }
  std::cout << "lat " << GetParam() << ": worst round trip " << worst_m << " m\n";
  // The floor is the degrees themselves: one ulp of a latitude near 45 deg is 7.1e-15 deg, 0.8 nm.
  EXPECT_LT(worst_m, 2e-9);
}

TEST_P(LocalFrameTest, DistancesFromTheCentreAreGeodesic) {
  const LonLat centre{-125.0, GetParam()};
  const LocalFrame frame(centre);
  EXPECT_LT(frame.ToLocal(centre).norm(), 1e-9);
  for (const Vec2& p : RingPoints()) {
    EXPECT_NEAR(GeodesicDistance(centre, frame.ToGeographic(p)), p.norm(), 1e-6);
  }
  // x east and y north at the centre: a point due north keeps the centre's longitude.
  EXPECT_NEAR(frame.ToGeographic(Vec2(0.0, 100e3)).lon_deg, centre.lon_deg, 1e-12);
  EXPECT_GT(frame.ToGeographic(Vec2(100e3, 0.0)).lon_deg, centre.lon_deg);
}

// Pairs 200-500 km apart, both within 250 km of the centre: the planar distance is the geodesic
// one to the projection's distortion, about (r / R)^2 / 6 <= 2.6e-4.
TEST_P(LocalFrameTest, DistancesBetweenPointsAreGeodesicToFivePartsIn1e4) {
  const LocalFrame frame({-125.0, GetParam()});
  const std::vector<Vec2> points = RingPoints();
  double worst = 0.0;
  int pairs = 0;
  for (const Vec2& a : points) {
    for (const Vec2& b : points) {
      const double planar_m = (a - b).norm();
      if (planar_m < 200e3 || planar_m > 500e3) continue;
      const double geodesic_m = GeodesicDistance(frame.ToGeographic(a), frame.ToGeographic(b));
      worst = std::max(worst, std::abs(planar_m - geodesic_m) / geodesic_m);
      ++pairs;
    }
  }
  std::cout << "lat " << GetParam() << ": " << pairs
            << " pairs 200-500 km apart, worst relative distance error " << worst << "\n";
  ASSERT_GT(pairs, 100);
  EXPECT_LT(worst, 5e-4);
}

// The Jacobian of the inverse projection matches central differences of ToGeographic.
TEST_P(LocalFrameTest, JacobianMatchesFiniteDifferences) {
  const LocalFrame frame({-125.0, GetParam()});
  constexpr double kStepM = 1.0;
  for (const Vec2& p : RingPoints()) {
    const GeographicWithJacobian g = frame.ToGeographicWithJacobian(p);
    const LonLat direct = frame.ToGeographic(p);
    EXPECT_DOUBLE_EQ(g.lon_lat.lon_deg, direct.lon_deg);
    EXPECT_DOUBLE_EQ(g.lon_lat.lat_deg, direct.lat_deg);
    for (int c = 0; c < 2; ++c) {
      const Vec2 step = Vec2::Unit(c) * kStepM;
      const LonLat plus = frame.ToGeographic(p + step);
      const LonLat minus = frame.ToGeographic(p - step);
      const double dlon = (plus.lon_deg - minus.lon_deg) / (2.0 * kStepM);
      const double dlat = (plus.lat_deg - minus.lat_deg) / (2.0 * kStepM);
      const double scale = g.jacobian_deg_per_m.cwiseAbs().maxCoeff();
      EXPECT_NEAR(g.jacobian_deg_per_m(0, c), dlon, 1e-6 * scale);
      EXPECT_NEAR(g.jacobian_deg_per_m(1, c), dlat, 1e-6 * scale);
    }
  }
  // At the centre it is diag(1 / metres per degree).
  const GeographicWithJacobian c = frame.ToGeographicWithJacobian(Vec2::Zero());
  const Vec2 metres_per_deg = MetresPerDegree(GetParam());
  EXPECT_NEAR(c.jacobian_deg_per_m(0, 0) * metres_per_deg.x(), 1.0, 1e-12);
  EXPECT_NEAR(c.jacobian_deg_per_m(1, 1) * metres_per_deg.y(), 1.0, 1e-12);
  EXPECT_NEAR(c.jacobian_deg_per_m(0, 1), 0.0, 1e-18);
  EXPECT_NEAR(c.jacobian_deg_per_m(1, 0), 0.0, 1e-18);
}

INSTANTIATE_TEST_SUITE_P(Latitudes, LocalFrameTest, testing::Values(45.0, 75.0),
                         [](const testing::TestParamInfo<double>& param_info) {
                           return "Lat" + std::to_string(static_cast<int>(param_info.param)) + "N";
                         });

// The derivative of geodesic distance along a meridian and along a parallel (over +-0.0005 deg).
TEST(LocalFrameMetresPerDegreeTest, MatchesGeodesicDistances) {
  for (double lat : {0.0, 45.0, 75.0}) {
    const Vec2 metres_per_deg = MetresPerDegree(lat);
    const double north_m = GeodesicDistance({0.0, lat - 0.0005}, {0.0, lat + 0.0005}) / 0.001;
    const double east_m = GeodesicDistance({-0.0005, lat}, {0.0005, lat}) / 0.001;
    EXPECT_NEAR(metres_per_deg.y(), north_m, 1e-4) << lat;
    EXPECT_NEAR(metres_per_deg.x(), east_m, 1e-4) << lat;
  }
  EXPECT_NEAR(MetresPerDegree(0.0).x(), 111319.49079, 1e-5);  // a pi / 180
}

}  // namespace
}  // namespace zermelo::core
