// DESIGN.md's public cases of the meandering-jet benchmark, typed once for every test and
// benchmark: start, goal, departure time, T* and the reference graph's optimum. Header only, so
// that any test or bench target that links core (for Vec2, that is Eigen) can include it.
#pragma once

#include <array>
#include <string_view>

#include "core/common/vec2.h"

namespace zermelo::test_support {

// The reference graph of DESIGN.md's table, and the vehicle's speed through the water.
inline constexpr double kJetGrid = 0.4;
inline constexpr int kJetSectors = 3;
inline constexpr double kJetSpeed = 0.5;

struct JetCase {
  std::string_view name;  // "P1"
  core::Vec2 start;
  core::Vec2 goal;
  double depart_time;    // t0
  double t_star;         // exact minimum travel time, from optimal control
  double graph_optimum;  // exact optimum of the discrete problem on the reference graph
};

inline const std::array<JetCase, 3> kJetCases = {{
    {"P1", {1.2, -2.0}, {8.8, 2.0}, 0.0, 8.518127515, 8.649322},
    {"P2", {8.8, 0.8}, {1.2, -0.8}, 0.0, 23.255552583, 23.830391},
    {"P3", {2.0, 3.6}, {7.6, -3.2}, 4.0, 11.438721795, 11.503098},
}};
inline const JetCase kJetP1 = kJetCases[0];
inline const JetCase kJetP2 = kJetCases[1];
inline const JetCase kJetP3 = kJetCases[2];

}  // namespace zermelo::test_support
