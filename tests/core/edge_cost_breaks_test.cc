// Steps that end on a gridded field's breaks (its time steps and cell boundaries): travel times
// within the tolerance of an independent high-accuracy integration, with fewer current model calls
// than steps that straddle the kinks. Fields, edges and departure times are drawn from a seeded
// generator.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <random>
#include <vector>

#include <boost/numeric/odeint/integrate/integrate_adaptive.hpp>
#include <boost/numeric/odeint/stepper/generation.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>
#include <gtest/gtest.h>

#include "core/cost/edge_cost.h"
#include "core/field/gridded_field.h"
#include "core/field/hold_last_field.h"
#include "core/forecast/forecast_data.h"
#include "core/geo/local_frame.h"

namespace zermelo::core {
namespace {

constexpr double kT0 = 1730084400.0;  // 2024-10-28T03:00:00Z
constexpr double kSpeed = 0.3;        // m/s through the water
const LocalFrame kFrame({-125.0, 48.0});

// A 16 x 12 regular grid of about 7 km cells, one depth, 3-hourly steps over two days, with
// random node currents up to 0.2 m/s (below the glider's speed, so most edges are feasible).
std::shared_ptr<ForecastData> RandomForecast(std::uint32_t seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> component(-0.14, 0.14);
  auto data = std::make_shared<ForecastData>();
  data->path = "random";
  for (int i = 0; i < 16; ++i) data->lon_deg.push_back(-125.5 + 0.09 * i);
  for (int j = 0; j < 12; ++j) data->lat_deg.push_back(47.7 + 0.065 * j);
  data->depth_m = {0.0};
  for (int n = 0; n < 17; ++n) data->time_unix_s.push_back(kT0 + 10800.0 * n);
  const std::size_t cells = data->n_lon() * data->n_lat();
  data->water_mask.assign(cells, 1);
  data->u_mps.resize(cells * data->n_time());
  data->v_mps.resize(cells * data->n_time());
  for (std::size_t k = 0; k < data->u_mps.size(); ++k) {
    data->u_mps[k] = static_cast<float>(component(random));
    data->v_mps[k] = static_cast<float>(component(random));
  }
  return data;
}

GriddedCurrentField MakeField(const std::shared_ptr<const ForecastData>& data,
                              const InterpolationOptions& options = {}) {
  Result<GriddedCurrentField> field = GriddedCurrentField::Create(data, kFrame, options);
  EXPECT_TRUE(field.ok()) << field.status().ToString();
  return std::move(field).value();
}

// Independent reference: dt/ds = 1 / s(x(s), t) by Boost's Dormand-Prince 5(4) at 1e-12 straight
// from the field's Velocity(), which steps across the kinks with its own control. Nothing when
// the ground speed falls below a tenth of V (ill-conditioned) or the line leaves the field.
std::optional<double> ReferenceEdgeTime(const CurrentField& field, const Vec2& a, const Vec2& b,
                                        double t0) {
  namespace odeint = boost::numeric::odeint;
  const double length = (b - a).norm();
  const Vec2 e = (b - a) / length;
  bool feasible = true;
  // The state is the time since t0: its tolerance is then relative to the edge's time, not to
  // the Unix time (1.7e9 s, where 1e-12 would allow a millisecond per step).
  const auto pace = [&](const double& elapsed, double& dt_ds, double s) {
    const Vec2 w = field.Velocity(a + s * e, 0, t0 + elapsed);
    const double along = e.dot(w);
    const double disc = along * along + kSpeed * kSpeed - w.squaredNorm();
    const double ground = disc >= 0 ? along + std::sqrt(disc) : -1;
    if (!(ground >= 0.1 * kSpeed)) feasible = false;
    dt_ds = feasible ? 1.0 / ground : 0.0;
  };
  double elapsed = 0.0;
  odeint::integrate_adaptive(
      odeint::make_controlled<odeint::runge_kutta_dopri5<double>>(1e-12, 1e-12), pace, elapsed, 0.0,
      length, length / 64);
  if (!feasible) return std::nullopt;
  return elapsed;
}

struct Edge {
  Vec2 a;
  Vec2 b;
  double t0 = 0.0;
};

// Edges of 2 to 9 km anywhere inside the grid, departing at any time of its first day and a half.
std::vector<Edge> RandomEdges(std::uint32_t seed, int count) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> x(-35000.0, 40000.0);
  std::uniform_real_distribution<double> y(-28000.0, 35000.0);
  std::uniform_real_distribution<double> length(2000.0, 9000.0);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * M_PI);
  std::uniform_real_distribution<double> depart(0.0, 1.5 * 86400.0);
  std::vector<Edge> edges;
  for (int i = 0; i < count; ++i) {
    const Vec2 a(x(random), y(random));
    const double l = length(random);
    const double angle_rad = angle(random);
    edges.push_back(
        {a, a + l * Vec2(std::cos(angle_rad), std::sin(angle_rad)), kT0 + depart(random)});
  }
  return edges;
}

TEST(FieldBreaksTest, TimeBreaksAreTheStepsOrTheMidpointsBetweenThem) {
  const auto data = RandomForecast(1);
  const GriddedCurrentField linear = MakeField(data);
  ASSERT_EQ(linear.TimeBreaks().size(), data->time_unix_s.size());
  EXPECT_TRUE(std::equal(linear.TimeBreaks().begin(), linear.TimeBreaks().end(),
                         data->time_unix_s.begin()));
  const GriddedCurrentField nearest =
      MakeField(data, {.space = SpaceScheme::kNearest, .time = AxisScheme::kNearest});
  ASSERT_EQ(nearest.TimeBreaks().size(), data->time_unix_s.size() - 1);
  EXPECT_DOUBLE_EQ(nearest.TimeBreaks()[0], kT0 + 5400.0);
  // A wrapper shows its inner field's breaks.
  const HoldLastField held(std::make_shared<GriddedCurrentField>(linear));
  EXPECT_EQ(held.TimeBreaks().size(), data->time_unix_s.size());
}

TEST(FieldBreaksTest, SpaceBreaksLieOnCellBoundariesAndFindEveryCrossing) {
  const auto data = RandomForecast(2);
  const GriddedCurrentField field = MakeField(data);
  std::vector<double> fractions;
  int crossings = 0;
  for (const Edge& edge : RandomEdges(3, 200)) {
    double ax = 0;
    double ay = 0;
    double bx = 0;
    double by = 0;
    if (!field.LocateIndex(edge.a, ax, ay) || !field.LocateIndex(edge.b, bx, by)) continue;
    field.SpaceBreaks(edge.a, edge.b, fractions);
    const auto lines_between = [](double from, double to) {
      return std::abs(std::floor(to) - std::floor(from));
    };
    ASSERT_EQ(fractions.size(), lines_between(ax, bx) + lines_between(ay, by));
    ASSERT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
    for (double f : fractions) {
      double fx = 0;
      double fy = 0;
      ASSERT_TRUE(field.LocateIndex(edge.a + f * (edge.b - edge.a), fx, fy));
      // On a node line: within a millimetre of the edge's length (index units are ~7 km).
      const double off = std::min(std::abs(fx - std::round(fx)), std::abs(fy - std::round(fy)));
      EXPECT_LT(off, 1e-6) << "fraction " << f;
    }
    crossings += static_cast<int>(fractions.size());
  }
  EXPECT_GT(crossings, 100);
}

TEST(EdgeCostBreaksTest, StepsOnBreaksKeepTheTimeAndSaveCurrentModelCalls) {
  for (std::uint32_t seed : {11U, 12U, 13U}) {
    const auto data = RandomForecast(seed);
    const GriddedCurrentField field = MakeField(data);
    FieldProbe with_probe(field);
    FieldProbe without_probe(field);
    EdgeCost with_breaks({.speed = kSpeed}, with_probe);
    EdgeCost without_breaks(
        {.speed = kSpeed, .aim_at_time_breaks = false, .split_at_space_breaks = false},
        without_probe);
    int compared = 0;
    double worst_with = 0;
    double worst_without = 0;
    for (const Edge& edge : RandomEdges(seed + 100, 60)) {
      const std::optional<double> reference = ReferenceEdgeTime(field, edge.a, edge.b, edge.t0);
      const std::optional<double> with = with_breaks.TravelTime(edge.a, edge.b, edge.t0);
      const std::optional<double> without = without_breaks.TravelTime(edge.a, edge.b, edge.t0);
      if (!reference) continue;
      ASSERT_TRUE(with && without) << "seed " << seed << " edge from " << edge.a.transpose();
      worst_with = std::max(worst_with, std::abs(*with - *reference) / *reference);
      worst_without = std::max(worst_without, std::abs(*without - *reference) / *reference);
      ++compared;
    }
    EXPECT_GT(compared, 40) << "seed " << seed;
    // The tolerance is 1e-5 per segment. Steps across kinks miss it now and then (the error
    // estimate of a step that straddles one is itself wrong), so only steps on breaks are held
    // to it.
    EXPECT_LT(worst_with, 1e-5) << "seed " << seed;
    const double ratio =
        static_cast<double>(with_probe.calls()) / static_cast<double>(without_probe.calls());
    std::printf("seed %u: %d edges, worst error %.1e (breaks) %.1e (none), CMC ratio %.3f\n", seed,
                compared, worst_with, worst_without, ratio);
    EXPECT_LT(ratio, 0.8) << "seed " << seed;
  }
}

}  // namespace
}  // namespace zermelo::core
