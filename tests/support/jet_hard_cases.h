// The hard-case set of the meandering jet (issue 15): missions drawn by a seeded generator, not
// picked by hand, each with its exact optimum T* from optimal control (core/control).
//
// Distribution: case i draws from its own std::mt19937_64, seeded by (seed, i) through
// std::seed_seq, so any subset can be generated alone. It belongs to stratum i % 6, so each
// stratum holds about count / 6 cases:
//   0, 3  crossing:      start uniform; goal uniform on the other side of the jet's axis
//                        y = B(t0) cos(k (x - c t0)) at the departure time;
//   1, 4  strong start:  start uniform among the points where |w(start, t0)| >= 2 V (a thin strip
//                        along the axis, empty at some phases: then x is drawn again); goal
//                        uniform;
//   2     into the core: start uniform; goal uniform among the points where |w(goal, t0)| >= V;
//   5     free:          start and goal uniform.
// "Uniform" is over the domain inset by kEdgeMargin (a start or goal on the edge of the graph
// has half a stencil), with the goal at least kMinDistance from the start (a route of several
// edges); the departure time t0 is uniform over one period of the meander at a fixed point,
// 2 pi / (k c) (about 62.3, which also spans four periods of the amplitude B(t)). The strata
// force at least a third of the set across the core; any case may cross by chance as well.
//
// Rejected, and drawn again from the case's stream (so the set stays a function of the seed):
//   - no heading reaches the goal within kTStarHorizon (SolveZermelo: NOT_FOUND);
//   - the optimal path leaves the inset domain (comes within kEdgeMargin of the edge or goes
//     beyond): the graph searches cannot follow it there (at the edge a vertex has half a
//     stencil, beyond there are none), so T* would not be the optimum of the problem they solve.
// Nothing else is rejected, and nothing depends on how a planner does on a case.
#pragma once

#include <cstdint>
#include <vector>

#include "core/common/status.h"
#include "core/common/vec2.h"
#include "core/control/zermelo_shooting.h"
#include "core/field/analytic_fields.h"
#include "tests/support/jet_cases.h"  // kJetSpeed, V of DESIGN.md

namespace zermelo::test_support {

struct JetHardCase {
  int id = 0;  // position in the set
  core::Vec2 start = core::Vec2::Zero();
  core::Vec2 goal = core::Vec2::Zero();
  double depart_time = 0.0;
  bool crosses_core = false;              // start and goal on opposite sides of the axis at t0
  bool starts_in_strong_current = false;  // |w(start, t0)| >= 2 V
  double t_star = 0.0;                    // exact minimum travel time (SolveZermelo)
  double initial_heading_rad = 0.0;       // of the optimal path, through the water
  int stratum = 0;                        // i % 6, see above
};

inline constexpr double kEdgeMargin = 0.2;
inline constexpr double kMinDistance = 1.6;
inline constexpr double kTStarHorizon = 80.0;
inline constexpr std::uint64_t kJetHardCaseSeed = 15;
inline constexpr int kJetHardCaseCount = 42;

// The shooting options the set's T* comes from.
core::ShootingOptions JetTStarOptions();

// The side of the jet's axis p lies on at time t: +1 north of it, -1 south (0 on it).
int AxisSide(const core::MeanderingJet& jet, const core::Vec2& p, double t);

// The fixed set: GenerateJetHardCases(kJetHardCaseSeed, kJetHardCaseCount), computed once per
// process and then shared (read-only); aborts if generation fails, which is a bug.
const std::vector<JetHardCase>& JetHardCases();

// How many candidates GenerateJetHardCases rejected, and why (for the reports).
struct JetHardCaseRejects {
  int unreachable = 0;
  int leaves_domain = 0;
};

// Case `id` (>= 0) of the set drawn from `seed`, as described above, with T*. Deterministic.
// INVALID_ARGUMENT for a negative id; INTERNAL when the shooting solver fails for another reason
// than an unreachable goal. `rejects`, if given, has the rejected draws added to it.
core::Result<JetHardCase> GenerateJetHardCase(std::uint64_t seed, int id,
                                              JetHardCaseRejects* rejects = nullptr);
// Cases 0 .. count - 1 (count >= 1, else INVALID_ARGUMENT).
core::Result<std::vector<JetHardCase>> GenerateJetHardCases(std::uint64_t seed, int count,
                                                            JetHardCaseRejects* rejects = nullptr);

}  // namespace zermelo::test_support
