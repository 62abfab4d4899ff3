#include "core/route/refinement.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "core/common/format.h"
#include "core/control/trajectory_legs.h"
#include "core/control/zermelo_shooting.h"
#include "core/route/smoothing.h"

namespace zermelo::core {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kArmijo = 1e-4;                // sufficient decrease of the line search
constexpr int kMaxBacktracks = 30;              // halvings of the step before the search gives up
constexpr double kFirstStepFraction = 0.05;     // of the mean leg length, for a fresh Hessian
constexpr double kGradientStepFraction = 1e-5;  // of the path length, for finite differences

enum class Exit { kConverged, kIterations, kStopped };

class Refiner {
 public:
  Refiner(const FlightContext& context, const RefinementOptions& options, const StopCondition& stop,
          std::vector<Vec2> points, std::vector<double> times)
      : options_(options),
        stop_(stop),
        flyer_(context),
        points_(std::move(points)),
        times_(std::move(times)) {}

  // Optimise, split, optimise again, until converged with max_waypoints points.
  void Run(RefinementStats& stats) {
    while (true) {
      const Exit exit = Optimise(stats);
      if (exit == Exit::kStopped) stats.termination = StopTermination(stop_);
      if (exit == Exit::kIterations && !IsStop(stats.termination)) {
        stats.termination = Termination::kIterationCap;
      }
      if (exit != Exit::kConverged || static_cast<int>(points_.size()) >= options_.max_waypoints) {
        break;
      }
      Split();
      ++stats.splits;
    }
    stats.legs_flown = flyer_.legs_flown();
    stats.current_model_calls = flyer_.current_model_calls();
  }

  const std::vector<Vec2>& points() const { return points_; }
  const std::vector<double>& times() const { return times_; }

 private:
  Eigen::Index Dimension() const { return 2 * static_cast<Eigen::Index>(points_.size() - 2); }
  Eigen::VectorXd Pack() const {
    Eigen::VectorXd x(Dimension());
    for (std::size_t k = 1; k + 1 < points_.size(); ++k) {
      x.segment<2>(2 * static_cast<Eigen::Index>(k - 1)) = points_[k];
    }
    return x;
  }
  std::vector<Vec2> Unpack(const Eigen::VectorXd& x) const {
    std::vector<Vec2> points = points_;
    for (std::size_t k = 1; k + 1 < points.size(); ++k) {
      points[k] = x.segment<2>(2 * static_cast<Eigen::Index>(k - 1));
    }
    return points;
  }
  double MeanLegLength() const {
    double length = 0.0;
    for (std::size_t k = 0; k + 1 < points_.size(); ++k) {
      length += (points_[k + 1] - points_[k]).norm();
    }
    return length / static_cast<double>(points_.size() - 1);
  }

  // Forward differences of the arrival time; moving waypoint k changes nothing before leg k - 1,
  // so each difference re-flies only from there. A step into infeasibility uses the backward one.
  Eigen::VectorXd Gradient() {
    const double h =
        kGradientStepFraction * MeanLegLength() * static_cast<double>(points_.size() - 1);
    const double f0 = times_.back();
    Eigen::VectorXd g = Eigen::VectorXd::Zero(Dimension());
    std::vector<Vec2> points = points_;
    for (std::size_t k = 1; k + 1 < points.size(); ++k) {
      for (int c = 0; c < 2; ++c) {
        const double original = points[k][c];
        points[k][c] = original + h;
        const double plus = flyer_.ArrivalFrom(points, k - 1, times_[k - 1]);
        double slope = 0.0;
        if (std::isfinite(plus)) {
          slope = (plus - f0) / h;
        } else {
          points[k][c] = original - h;
          const double minus = flyer_.ArrivalFrom(points, k - 1, times_[k - 1]);
          if (std::isfinite(minus)) slope = (f0 - minus) / h;
        }
        points[k][c] = original;
        g[2 * static_cast<Eigen::Index>(k - 1) + c] = slope;
      }
    }
    return g;
  }

  Exit Optimise(RefinementStats& stats) {
    if (points_.size() < 3) return Exit::kConverged;
    const Eigen::Index n = Dimension();
    Eigen::VectorXd x = Pack();
    double f = times_.back();
    Eigen::VectorXd g = Gradient();
    const auto fresh_hessian = [&] {
      const double norm = g.norm();
      const double scale = norm > 0.0 ? kFirstStepFraction * MeanLegLength() / norm : 1.0;
      return Eigen::MatrixXd(scale * Eigen::MatrixXd::Identity(n, n));
    };
    Eigen::MatrixXd inverse_hessian = fresh_hessian();
    bool fresh = true;
    while (true) {
      if (stats.iterations >= options_.max_iterations) return Exit::kIterations;
      if (stop_.ShouldStop()) return Exit::kStopped;
      if (g.squaredNorm() == 0.0) return Exit::kConverged;
      ++stats.iterations;
      Eigen::VectorXd direction = -inverse_hessian * g;
      if (!(g.dot(direction) < 0.0)) {
        inverse_hessian = fresh_hessian();
        fresh = true;
        direction = -inverse_hessian * g;
      }
      const double slope = g.dot(direction);
      std::optional<std::vector<Vec2>> accepted;
      double f_new = kInf;
      Eigen::VectorXd x_new;
      double alpha = 1.0;
      for (int tries = 0; tries < kMaxBacktracks; ++tries, alpha *= 0.5) {
        x_new = x + alpha * direction;
        std::vector<Vec2> trial = Unpack(x_new);
        f_new = flyer_.ArrivalFrom(trial, 0, times_.front());
        if (f_new <= f + kArmijo * alpha * slope) {
          accepted = std::move(trial);
          break;
        }
      }
      if (!accepted) {
        if (fresh) return Exit::kConverged;
        inverse_hessian = fresh_hessian();
        fresh = true;
        continue;
      }
      std::optional<std::vector<double>> times = flyer_.FlyFrom(*accepted, 0, times_.front());
      if (!times) return Exit::kConverged;  // cannot happen: the same flight just succeeded
      points_ = std::move(*accepted);
      times_ = std::move(*times);
      const double gain = f - times_.back();
      const Eigen::VectorXd g_new = Gradient();
      const Eigen::VectorXd s = x_new - x;
      const Eigen::VectorXd y = g_new - g;
      const double sy = s.dot(y);
      if (sy > 1e-12 * s.norm() * y.norm()) {
        // BFGS update of the inverse Hessian.
        const Eigen::VectorXd hy = inverse_hessian * y;
        inverse_hessian += ((sy + y.dot(hy)) / (sy * sy)) * (s * s.transpose()) -
                           (hy * s.transpose() + s * hy.transpose()) / sy;
        fresh = false;
      }
      x = x_new;
      f = times_.back();
      g = g_new;
      if (gain < options_.relative_tolerance * (f - times_.front())) return Exit::kConverged;
    }
  }

  // Midpoints of the longest legs (by duration), at most one per leg, up to max_waypoints.
  void Split() {
    const std::size_t legs = points_.size() - 1;
    const auto extra =
        std::min(legs, static_cast<std::size_t>(options_.max_waypoints) - points_.size());
    std::vector<std::size_t> order(legs);
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return times_[a + 1] - times_[a] > times_[b + 1] - times_[b];
    });
    std::vector<bool> split(legs, false);
    for (std::size_t i = 0; i < extra; ++i) split[order[i]] = true;
    std::vector<Vec2> points{points_.front()};
    for (std::size_t k = 0; k < legs; ++k) {
      if (split[k]) points.emplace_back(0.5 * (points_[k] + points_[k + 1]));
      points.push_back(points_[k + 1]);
    }
    std::optional<std::vector<double>> times = flyer_.FlyFrom(points, 0, times_.front());
    if (!times) return;  // a midpoint stays on its leg: cannot happen
    points_ = std::move(points);
    times_ = std::move(*times);
  }

  const RefinementOptions& options_;
  const StopCondition& stop_;
  LegFlyer flyer_;
  std::vector<Vec2> points_;
  std::vector<double> times_;
};

// A route and its re-flown times.
struct Route {
  std::vector<Vec2> points;
  std::vector<double> times;
};

// Whether the continuous trajectory keeps inside the domain and clear of obstacles between its
// recorded steps (the same test as the legs' own, on the short chords of the steps).
bool TrajectoryClear(const std::vector<TrajectoryPoint>& trajectory, const FlightContext& context) {
  const Box domain = context.field->Domain();
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    if (!domain.Contains(trajectory[i].position)) return false;
    if (context.obstacles != nullptr && i > 0 &&
        context.obstacles->SegmentBlocked(trajectory[i - 1].position, trajectory[i].position)) {
      return false;
    }
  }
  return true;
}

// The index of the first leg of `points` that cannot be flown from `depart`, or none.
std::optional<std::size_t> FirstUnflyableLeg(const std::vector<Vec2>& points, double depart,
                                             LegFlyer& flyer) {
  double t = depart;
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    const std::optional<double> leg = flyer.FlyLeg(points[k], points[k + 1], t);
    if (!leg) return k;
    t += *leg;
  }
  return std::nullopt;
}

// Straight legs along the optimal trajectory from `start` to `goal`, every one of them flyable
// (held, clear of obstacles, inside the domain), at most max_waypoints: waypoints where it turns
// (TrajectoryWaypoints), and a leg that cannot be flown split where the trajectory is midway along
// it. When the cap leaves no room for such splits, fewer waypoints go to the turns. None when no
// such polyline exists within the cap. Counts its flights in `stats`.
std::optional<std::vector<Vec2>> ControlPolyline(const std::vector<TrajectoryPoint>& trajectory,
                                                 const Vec2& start, const Vec2& goal,
                                                 const FlightContext& context,
                                                 const RefinementOptions& options,
                                                 RefinementStats& stats) {
  const auto cap = static_cast<std::size_t>(options.max_waypoints);
  const double tolerance = options.control_deviation * (goal - start).norm();
  LegFlyer flyer(context);
  std::optional<std::vector<Vec2>> found;
  for (std::size_t turns = cap; turns >= 2 && !found; --turns) {
    std::vector<std::size_t> indices =
        TrajectoryWaypoints(trajectory, static_cast<int>(turns), tolerance);
    while (true) {
      std::vector<Vec2> points;
      points.reserve(indices.size());
      for (const std::size_t i : indices) points.push_back(trajectory[i].position);
      points.front() = start;
      points.back() = goal;  // the trajectory ends within the solver's goal tolerance of it
      const std::optional<std::size_t> bad = FirstUnflyableLeg(points, trajectory.front().t, flyer);
      if (!bad) {
        found = std::move(points);
        break;
      }
      if (indices.size() >= cap || !SplitTrajectoryLeg(trajectory, indices, *bad)) break;
    }
  }
  stats.legs_flown += flyer.legs_flown();
  stats.current_model_calls += flyer.current_model_calls();
  return found;
}

// The control seed: the fastest extremal within `best`'s time, as straight legs, polished. Fills
// the control fields of `stats`; returns the polished route only when it re-flies faster.
std::optional<Route> ControlRoute(const Route& best, const FlightContext& context,
                                  const RefinementOptions& options, const StopCondition& stop,
                                  RefinementStats& stats) {
  const Vec2 start = best.points.front();
  const Vec2 goal = best.points.back();
  const double depart = best.times.front();
  const double bound = best.times.back() - depart;
  ShootingOptions shooting;
  shooting.speed = context.cost.speed;
  shooting.depth_m = context.depth_m;
  // No extremal slower than the route in hand can be the optimum: it is the horizon.
  shooting.max_time = bound * (1.0 + 1e-9);
  shooting.goal_tolerance = std::max(1e-12, 1e-10 * (goal - start).norm());
  shooting.max_trajectories = options.control_max_trajectories;
  const Result<OptimalTrajectory> optimum =
      SolveZermelo(*context.field, start, goal, depart, shooting, stop);
  if (!optimum.ok()) {
    const bool stopped = optimum.status().code() == StatusCode::kCancelled ||
                         optimum.status().code() == StatusCode::kDeadlineExceeded;
    if (stopped) stats.termination = StopTermination(stop);
    stats.control = stopped ? ControlSeed::kOff : ControlSeed::kNotConverged;
    stats.control_detail = optimum.status().message();
    return std::nullopt;
  }
  stats.control_trajectories = optimum->trajectories_flown;
  if (!TrajectoryClear(optimum->points, context)) {
    stats.control = ControlSeed::kBlocked;
    return std::nullopt;
  }
  stats.control_travel_time = optimum->travel_time;
  std::optional<std::vector<Vec2>> points =
      ControlPolyline(optimum->points, start, goal, context, options, stats);
  if (!points) {
    stats.control = ControlSeed::kUnflyable;
    return std::nullopt;
  }
  std::optional<std::vector<double>> times = FlyPolyline(*points, depart, context);
  if (!times) {  // cannot happen: ControlPolyline flew every leg
    stats.control = ControlSeed::kUnflyable;
    return std::nullopt;
  }
  RefinementStats polish;
  polish.iterations = stats.iterations;
  Refiner refiner(context, options, stop, std::move(*points), std::move(*times));
  refiner.Run(polish);
  stats.iterations = polish.iterations;
  stats.legs_flown += polish.legs_flown;
  stats.current_model_calls += polish.current_model_calls;
  stats.splits += polish.splits;
  if (IsStop(polish.termination) || stats.termination == Termination::kCompleted) {
    stats.termination = polish.termination;  // a stop wins, then the iteration cap
  }
  if (!(refiner.times().back() < best.times.back())) {
    stats.control = ControlSeed::kNotFaster;
    return std::nullopt;
  }
  stats.control = ControlSeed::kUsed;
  return Route{refiner.points(), refiner.times()};
}

}  // namespace

std::string_view ControlSeedName(ControlSeed seed) {
  switch (seed) {
    case ControlSeed::kOff:
      return "off";
    case ControlSeed::kUsed:
      return "used";
    case ControlSeed::kNotFaster:
      return "not-faster";
    case ControlSeed::kNotConverged:
      return "not-converged";
    case ControlSeed::kBlocked:
      return "blocked";
    case ControlSeed::kUnflyable:
      return "unflyable";
  }
  return "unknown";
}

Status RefinementOptions::Validate() const {
  if (max_waypoints < 2) {
    return InvalidArgument("max_waypoints: must be at least 2 (got " +
                           std::to_string(max_waypoints) + ")");
  }
  if (max_waypoints > kMaxRefinementWaypoints) {
    return InvalidArgument("max_waypoints: must be at most " +
                           std::to_string(kMaxRefinementWaypoints) + " (got " +
                           std::to_string(max_waypoints) + ")");
  }
  if (max_iterations <= 0) {
    return InvalidArgument("max_iterations: must be positive (got " +
                           std::to_string(max_iterations) + ")");
  }
  if (!(relative_tolerance > 0.0) || !std::isfinite(relative_tolerance)) {
    return InvalidArgument("relative_tolerance: must be a positive number (got " +
                           FormatNumber(relative_tolerance) + ")");
  }
  if (!(control_deviation >= 0.0) || !(control_deviation < 1.0)) {
    return InvalidArgument("control_deviation: must be in [0, 1) (got " +
                           FormatNumber(control_deviation) + ")");
  }
  if (control_max_trajectories < 256) {
    return InvalidArgument("control_max_trajectories: must be at least 256 (got " +
                           std::to_string(control_max_trajectories) + ")");
  }
  return OkStatus();
}

Result<RefinedPath> RefinePath(const std::vector<PathPoint>& path, const FlightContext& context,
                               const RefinementOptions& options, const StopCondition& stop) {
  if (Status status = options.Validate(); !status.ok()) return status;
  if (Status status = ValidatePathToFly(path, context); !status.ok()) return status;
  std::vector<Vec2> points;
  points.reserve(path.size());
  for (const PathPoint& point : path) points.push_back(point.position);
  std::optional<std::vector<double>> times = FlyPolyline(points, path.front().time, context);
  if (!times) return InvalidArgument("path: cannot be flown in this context");

  Route best{points, *times};
  Refiner refiner(context, options, stop, points, std::move(*times));
  RefinedPath result;
  refiner.Run(result.stats);
  if (refiner.times().back() < best.times.back()) best = {refiner.points(), refiner.times()};
  if (options.optimal_control && best.points.size() >= 2) {
    if (stop.ShouldStop()) {
      result.stats.termination = StopTermination(stop);  // the control seed was never tried
    } else if (std::optional<Route> control =
                   ControlRoute(best, context, options, stop, result.stats)) {
      best = std::move(*control);
    }
  }
  result.path.reserve(best.points.size());
  for (std::size_t i = 0; i < best.points.size(); ++i) {
    result.path.push_back({best.points[i], best.times[i]});
  }
  return result;
}

}  // namespace zermelo::core
