#include "tests/support/jet_hard_cases.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <random>
#include <string>
#include <utility>

namespace zermelo::test_support {
namespace {

using core::Vec2;

constexpr double kStripStep = 1e-3;  // the y scan that finds the strong-current strips
constexpr int kMaxRedraws = 10000;   // a bug guard: every loop below ends in a few draws

class CaseDrawer {
 public:
  CaseDrawer(const core::MeanderingJet& jet, std::seed_seq& seeds) : jet_(jet), rng_(seeds) {
    const core::Box domain = jet.Domain();
    low_ = domain.min + Vec2(kEdgeMargin, kEdgeMargin);
    high_ = domain.max - Vec2(kEdgeMargin, kEdgeMargin);
  }

  double Uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }
  Vec2 UniformPoint() { return {Uniform(low_.x(), high_.x()), Uniform(low_.y(), high_.y())}; }
  double DepartTime() {
    const auto& p = jet_.parameters();
    return Uniform(0.0, 2.0 * std::numbers::pi / (p.k * p.c));
  }

  // A point uniform over {|w(p, t)| >= threshold} (on a kStripStep scan in y, jittered within a
  // step, checked again): x is drawn again where no such y exists. The region is a strip along the
  // axis, so one column of y scanned at a time is enough.
  Vec2 PointInCurrentAtLeast(double threshold, double t) {
    for (int attempt = 0; attempt < kMaxRedraws; ++attempt) {
      const double x = Uniform(low_.x(), high_.x());
      std::vector<double> ys;
      const auto samples = static_cast<int>((high_.y() - low_.y()) / kStripStep);
      for (int i = 0; i <= samples; ++i) {
        const double y = low_.y() + i * kStripStep;
        if (jet_.Velocity(Vec2(x, y), 0.0, t).norm() >= threshold) ys.push_back(y);
      }
      if (ys.empty()) continue;
      for (int pick = 0; pick < kMaxRedraws; ++pick) {
        const auto index = std::uniform_int_distribution<std::size_t>(0, ys.size() - 1)(rng_);
        Vec2 p(x, ys[index] + Uniform(-0.5 * kStripStep, 0.5 * kStripStep));
        if (p.y() >= low_.y() && p.y() <= high_.y() &&
            jet_.Velocity(p, 0.0, t).norm() >= threshold) {
          return p;
        }
      }
    }
    std::abort();  // no such point anywhere: a bug in the field or the threshold
  }

  // A goal uniform over the inset domain, at least kMinDistance from the start and, if `side` is
  // not 0, on that side of the axis at time t.
  Vec2 Goal(const Vec2& start, int side, double t) {
    for (int attempt = 0; attempt < kMaxRedraws; ++attempt) {
      Vec2 goal = UniformPoint();
      if ((goal - start).norm() < kMinDistance) continue;
      if (side != 0 && AxisSide(jet_, goal, t) != side) continue;
      return goal;
    }
    std::abort();
  }

  // One candidate of stratum `stratum` (see the header), without T*.
  JetHardCase Draw(int stratum) {
    JetHardCase c;
    c.stratum = stratum;
    c.depart_time = DepartTime();
    const double t = c.depart_time;
    switch (stratum) {
      case 0:
      case 3:
        c.start = UniformPoint();
        c.goal = Goal(c.start, -AxisSide(jet_, c.start, t), t);
        break;
      case 1:
      case 4:
        c.start = PointInCurrentAtLeast(2.0 * kJetSpeed, t);
        c.goal = Goal(c.start, 0, t);
        break;
      case 2:
        c.start = UniformPoint();
        for (int attempt = 0; attempt < kMaxRedraws; ++attempt) {
          c.goal = PointInCurrentAtLeast(kJetSpeed, t);
          if ((c.goal - c.start).norm() >= kMinDistance) break;
        }
        break;
      default:
        c.start = UniformPoint();
        c.goal = Goal(c.start, 0, t);
        break;
    }
    const int start_side = AxisSide(jet_, c.start, t);
    c.crosses_core = start_side != 0 && start_side == -AxisSide(jet_, c.goal, t);
    c.starts_in_strong_current = jet_.Velocity(c.start, 0.0, t).norm() >= 2.0 * kJetSpeed;
    return c;
  }

 private:
  const core::MeanderingJet& jet_;
  std::mt19937_64 rng_;
  Vec2 low_;
  Vec2 high_;
};

bool StaysInside(const core::OptimalTrajectory& path, const core::Box& area) {
  return std::ranges::all_of(
      path.points, [&](const core::TrajectoryPoint& p) { return area.Contains(p.position); });
}

}  // namespace

core::ShootingOptions JetTStarOptions() {
  core::ShootingOptions options;
  options.speed = kJetSpeed;
  options.max_time = kTStarHorizon;
  // The solver's default scan of 256 headings: with 64 (enough for P1-P3) the refinement missed
  // the faster of two extremals on one case of this set (23, 16.395 for 15.616, which the grid 0.1
  // TVE beat); 1024 and 4096 agree with 256 on every case.
  options.initial_headings = 256;
  return options;
}

int AxisSide(const core::MeanderingJet& jet, const Vec2& p, double t) {
  const auto& j = jet.parameters();
  const double b = j.b0 + j.epsilon * std::cos(j.omega * t + j.theta);
  const double axis = b * std::cos(j.k * (p.x() - j.c * t));
  return p.y() > axis ? 1 : (p.y() < axis ? -1 : 0);
}

core::Result<JetHardCase> GenerateJetHardCase(std::uint64_t seed, int id,
                                              JetHardCaseRejects* rejects) {
  if (id < 0) return core::InvalidArgument("id must be non-negative");
  const core::MeanderingJet jet;
  const core::ShootingOptions options = JetTStarOptions();
  // Each case has its own stream, so that any subset of the set can be generated alone.
  std::seed_seq seeds{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32U),
                      static_cast<std::uint32_t>(id)};
  CaseDrawer drawer(jet, seeds);
  const core::Box inset{jet.Domain().min + Vec2(kEdgeMargin, kEdgeMargin),
                        jet.Domain().max - Vec2(kEdgeMargin, kEdgeMargin)};
  for (int draw = 0; draw < kMaxRedraws; ++draw) {
    JetHardCase c = drawer.Draw(id % 6);
    const core::Result<core::OptimalTrajectory> path =
        core::SolveZermelo(jet, c.start, c.goal, c.depart_time, options);
    if (!path.ok() && path.status().code() == core::StatusCode::kNotFound) {
      if (rejects != nullptr) ++rejects->unreachable;
      continue;
    }
    if (!path.ok()) {
      return core::Internal("case " + std::to_string(id) + ": " + path.status().ToString());
    }
    if (!StaysInside(*path, inset)) {
      if (rejects != nullptr) ++rejects->leaves_domain;
      continue;
    }
    c.id = id;
    c.t_star = path->travel_time;
    c.initial_heading_rad = path->initial_heading_rad;
    return c;
  }
  return core::Internal("case " + std::to_string(id) + ": every draw rejected");
}

core::Result<std::vector<JetHardCase>> GenerateJetHardCases(std::uint64_t seed, int count,
                                                            JetHardCaseRejects* rejects) {
  if (count < 1) return core::InvalidArgument("count must be at least 1");
  std::vector<JetHardCase> cases;
  for (int id = 0; id < count; ++id) {
    core::Result<JetHardCase> c = GenerateJetHardCase(seed, id, rejects);
    if (!c.ok()) return c.status();
    cases.push_back(*c);
  }
  return cases;
}

const std::vector<JetHardCase>& JetHardCases() {
  static const std::vector<JetHardCase> kCases = [] {
    core::Result<std::vector<JetHardCase>> generated =
        GenerateJetHardCases(kJetHardCaseSeed, kJetHardCaseCount);
    if (!generated.ok()) std::abort();
    return std::move(generated).value();
  }();
  return kCases;
}

}  // namespace zermelo::test_support
