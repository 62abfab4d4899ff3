#include "core/route/refinement.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "core/common/format.h"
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
      if (exit == Exit::kStopped) stats.stopped = true;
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

}  // namespace

Status RefinementOptions::Validate() const {
  if (max_waypoints < 2) {
    return InvalidArgument("max_waypoints: must be at least 2 (got " +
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

  const std::vector<double> input_times = *times;
  Refiner refiner(context, options, stop, points, std::move(*times));
  RefinedPath result;
  refiner.Run(result.stats);
  const bool better = refiner.times().back() < input_times.back();
  const std::vector<Vec2>& best = better ? refiner.points() : points;
  const std::vector<double>& best_times = better ? refiner.times() : input_times;
  result.path.reserve(best.size());
  for (std::size_t i = 0; i < best.size(); ++i) result.path.push_back({best[i], best_times[i]});
  return result;
}

}  // namespace zermelo::core
