#include "core/departure/departure_search.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <map>
#include <mutex>

#include <boost/math/tools/minima.hpp>

#include "core/common/format.h"
#include "core/common/status_macros.h"
#include "core/departure/travel_time_curve.h"

namespace zermelo::core {
namespace {

// Fine enough that the grid's minimum lies well inside Brent's bracket of +-1 sample step.
constexpr int kMinimaPointsPerInterval = 50;
constexpr int kPlotPointsPerInterval = 10;

std::size_t Index(int i) {
  return static_cast<std::size_t>(i);
}

Status NotFinite(const char* field, double value) {
  return InvalidArgument(std::string(field) + ": must be finite (got " + FormatNumber(value) + ")");
}

// Intervals of `step` from the window's beginning, the last one ending exactly at its end (and
// possibly shorter); one sample when the window is a single time.
int SampleCount(const DepartureOptions& options) {
  const double intervals = (options.window_end - options.window_begin) / options.step;
  // The 1e-9 keeps a window of 16 steps written as 15.9999999999 from getting a 1e-10 interval.
  return static_cast<int>(std::max(0.0, std::ceil(intervals - 1e-9))) + 1;
}

std::vector<double> SampleTimes(const DepartureOptions& options) {
  const int count = SampleCount(options);
  std::vector<double> times;
  times.reserve(Index(count));
  for (int i = 0; i + 1 < count; ++i) times.push_back(options.window_begin + i * options.step);
  times.push_back(options.window_end);
  return times;
}

Status StopStatus(const StopCondition& stop) {
  if (stop.Cancelled()) return {StatusCode::kCancelled, "departure search cancelled"};
  return {StatusCode::kDeadlineExceeded, "departure search: deadline exceeded"};
}

// What the concurrent evaluations share: the first error, the samples and refinements, and the
// progress count. One mutex guards it all, which also serialises the progress callback.
class Recorder {
 public:
  Recorder(const DepartureProgressCallback& progress, const StopCondition& stop,
           DepartureResult& result)
      : progress_(progress), stop_(stop), result_(result), sampled_(result.samples.size()) {}

  // One evaluation, recorded as sample `sample_index` (when sampling) or appended to the
  // refinements. Nothing when the search must abort (the reason is in status()).
  std::optional<DepartureSample> Evaluate(const DepartureEvaluator& evaluator, double depart_time,
                                          DepartureStage stage, int sample_index) {
    if (Failed()) return std::nullopt;
    if (stop_.ShouldStop()) return Fail(StopStatus(stop_));
    std::optional<Result<DepartureEvaluation>> evaluation;
    try {
      evaluation.emplace(evaluator(depart_time, stop_));
    } catch (const std::exception& e) {
      return Fail(Internal(std::string("departure evaluator threw: ") + e.what()));
    }
    if (!evaluation->ok()) {
      // An evaluation cut short by the stop is no error of the evaluator: the search stops.
      const StatusCode code = evaluation->status().code();
      const bool stop_code =
          code == StatusCode::kCancelled || code == StatusCode::kDeadlineExceeded;
      return Fail(stop_code && stop_.ShouldStop() ? StopStatus(stop_) : evaluation->status());
    }
    DepartureSample sample{.depart_time = depart_time,
                           .travel_time = (*evaluation)->travel_time,
                           .excluded_reason = (*evaluation)->excluded_reason};
    if (sample.travel_time) {
      if (!std::isfinite(*sample.travel_time) || *sample.travel_time < 0.0) {
        return Fail(InvalidArgument("evaluator: travel_time at departure " +
                                    FormatNumber(depart_time) + " must be finite and >= 0 (got " +
                                    FormatNumber(*sample.travel_time) + ")"));
      }
      sample.excluded_reason.clear();
    } else if (sample.excluded_reason.empty()) {
      sample.excluded_reason = "excluded (no reason given)";
    }
    const std::lock_guard lock(mutex_);
    ++result_.searches;
    if (stage == DepartureStage::kSampling) {
      result_.samples[Index(sample_index)] = sample;
      sampled_[Index(sample_index)] = true;
    } else {
      result_.refinements.push_back(sample);
    }
    if (progress_) {
      progress_({.stage = stage,
                 .evaluations_done = result_.searches,
                 .evaluations_planned = planned_,
                 .sample = sample});
    }
    return sample;
  }

  void SetPlanned(int planned) {
    const std::lock_guard lock(mutex_);
    planned_ = planned;
  }
  Status status() {
    const std::lock_guard lock(mutex_);
    return error_;
  }
  // Whether the search ended because `stop` fired (and not for another error).
  bool Stopped() {
    const std::lock_guard lock(mutex_);
    return !error_.ok() && stop_.ShouldStop() &&
           (error_.code() == StatusCode::kCancelled ||
            error_.code() == StatusCode::kDeadlineExceeded);
  }
  // Whether sample i was evaluated (a stop leaves some samples undone).
  bool Sampled(std::size_t i) {
    const std::lock_guard lock(mutex_);
    return sampled_[i];
  }

 private:
  bool Failed() {
    const std::lock_guard lock(mutex_);
    return !error_.ok();
  }
  std::nullopt_t Fail(Status status) {
    const std::lock_guard lock(mutex_);
    if (error_.ok()) error_ = std::move(status);  // the first error wins
    return std::nullopt;
  }

  const DepartureProgressCallback& progress_;
  const StopCondition& stop_;
  DepartureResult& result_;
  std::mutex mutex_;
  Status error_;
  int planned_ = 0;
  std::vector<bool> sampled_;
};

// "every sample is excluded: unreachable (12, first at 0), past the forecast's end (3, first at
// 14)".
std::string ExcludedSummary(const std::vector<DepartureSample>& samples) {
  std::map<std::string, std::pair<int, double>> reasons;  // reason -> (count, first time)
  std::vector<std::string> order;
  for (const DepartureSample& s : samples) {
    auto [it, inserted] = reasons.try_emplace(s.excluded_reason, 0, s.depart_time);
    if (inserted) order.push_back(s.excluded_reason);
    ++it->second.first;
  }
  std::string text;
  for (const std::string& reason : order) {
    const auto& [count, first] = reasons.at(reason);
    if (!text.empty()) text += ", ";
    text += reason + " (" + std::to_string(count) + ", first at " + FormatNumber(first) + ")";
  }
  return text;
}

// A bracket to refine with its share of the budget.
struct Refinement {
  DepartureBracket bracket;
  int budget = 0;
};

// Thrown by Brent's objective to leave boost's loop early; never crosses this file.
struct BudgetSpent {};
struct Aborted {};

// Brent's method on [lo, hi] in the variable x = (t - lo) / (hi - lo): boost's tolerance is
// relative to |x| plus a quarter of itself absolute, and departure times (seconds since the epoch)
// are far from 0, so the bracket is mapped to [0, 1] where 2.5 x tolerance x (hi - lo) bounds the
// error in t. `cached` answers for the sample times at the bracket's ends when they are comparable.
bool RunBrent(Refinement& refinement, double time_tolerance, const std::map<double, double>& cached,
              double excluded_penalty, const DepartureEvaluator& refine, Recorder& recorder) {
  DepartureBracket& bracket = refinement.bracket;
  const double lo = bracket.lo;
  const double hi = bracket.hi;
  const double width = hi - lo;
  auto objective = [&](double x) {
    const double t = x <= 0.0 ? lo : x >= 1.0 ? hi : lo + x * width;
    if (const auto it = cached.find(t); it != cached.end()) return it->second;
    if (bracket.evaluations >= refinement.budget) throw BudgetSpent{};
    ++bracket.evaluations;
    const std::optional<DepartureSample> sample =
        recorder.Evaluate(refine, t, DepartureStage::kRefining, -1);
    if (!sample) throw Aborted{};
    // An excluded departure is worse than any sample, by a finite margin: boost's parabolic steps
    // would turn an infinity into NaN.
    return sample->travel_time.value_or(excluded_penalty);
  };
  const double relative_tolerance = time_tolerance / (2.5 * width);
  const int bits = std::max(1, static_cast<int>(std::ceil(1.0 - std::log2(relative_tolerance))));
  auto iterations = static_cast<std::uintmax_t>(refinement.budget) + 1;  // the guard above binds
  try {
    boost::math::tools::brent_find_minima(objective, 0.0, 1.0, bits, iterations);
  } catch (const BudgetSpent&) {
    return true;
  } catch (const Aborted&) {
    return false;
  }
  return true;
}

// The brackets around the interpolant's lowest distinct local minima, with their budgets.
std::vector<Refinement> PlanRefinements(const TravelTimeCurve& curve,
                                        const std::vector<double>& times,
                                        const DepartureOptions& options) {
  std::vector<Refinement> refinements;
  for (const TravelTimeCurve::Minimum& minimum : curve.LocalMinima(kMinimaPointsPerInterval)) {
    if (static_cast<int>(refinements.size()) == options.refine_candidates) break;
    const TravelTimeCurve::Run& run = curve.runs()[Index(minimum.run)];
    const int j = minimum.nearest_sample;
    const double lo = times[Index(std::max(run.first, j - 1))];
    const double hi = times[Index(std::min(run.last, j + 1))];
    const bool repeated = std::any_of(refinements.begin(), refinements.end(), [&](const auto& r) {
      return r.bracket.lo == lo && r.bracket.hi == hi;
    });
    if (repeated) continue;
    refinements.push_back({.bracket = {.lo = lo,
                                       .hi = hi,
                                       .interpolant_depart_time = minimum.depart_time,
                                       .interpolant_travel_time = minimum.travel_time}});
  }
  // A bracket already narrower than the tolerance needs no Brent, unless only refine's times count
  // (then it gets one evaluation, at its middle).
  const auto needs_brent = [&](const Refinement& r) {
    return r.bracket.hi - r.bracket.lo > options.time_tolerance;
  };
  std::erase_if(refinements, [&](const Refinement& r) {
    return options.samples_are_candidates && !needs_brent(r);
  });
  // The budget in equal shares, the remainder to the best brackets; a bracket with none is dropped.
  const int count = static_cast<int>(refinements.size());
  for (int i = 0; i < count; ++i) {
    const int extra = i < options.max_refine_evaluations % count ? 1 : 0;
    refinements[Index(i)].budget = options.max_refine_evaluations / count + extra;
  }
  std::erase_if(refinements, [](const Refinement& r) { return r.budget == 0; });
  return refinements;
}

// The best of everything comparable, as (travel time, departure) so ties and thread counts agree.
std::optional<std::pair<double, double>> Best(const DepartureResult& result,
                                              bool samples_are_candidates) {
  std::optional<std::pair<double, double>> best;
  const auto consider = [&](const DepartureSample& s) {
    if (!s.travel_time) return;
    const std::pair<double, double> key{*s.travel_time, s.depart_time};
    if (!best || key < *best) best = key;
  };
  if (samples_are_candidates) std::for_each(result.samples.begin(), result.samples.end(), consider);
  std::for_each(result.refinements.begin(), result.refinements.end(), consider);
  return best;
}

// A search cut short by `stop` after `stage`: the best evaluation so far, or the stop's status
// when none is feasible. Samples of a coarser graph count only when no refinement is feasible:
// each is still a route the glider can fly.
Result<DepartureResult> Stopped(DepartureResult result, DepartureStage stage,
                                const DepartureOptions& options, const StopCondition& stop) {
  std::optional<std::pair<double, double>> best = Best(result, options.samples_are_candidates);
  if (!best) best = Best(result, true);
  if (!best) return StopStatus(stop);
  result.best_travel_time = best->first;
  result.best_depart_time = best->second;
  result.termination = StopTermination(stop);
  result.termination_stage = stage;
  return result;
}

}  // namespace

Status DepartureOptions::Validate() const {
  if (!std::isfinite(window_begin)) return NotFinite("window_begin", window_begin);
  if (!std::isfinite(window_end)) return NotFinite("window_end", window_end);
  if (window_end < window_begin) {
    return InvalidArgument("window_end: must be at least window_begin (got " +
                           FormatNumber(window_end) + " < " + FormatNumber(window_begin) + ")");
  }
  if (!(step > 0.0) || !std::isfinite(step)) {
    return InvalidArgument("step: must be positive and finite (got " + FormatNumber(step) + ")");
  }
  if ((window_end - window_begin) / step >= kMaxSamples) {
    return InvalidArgument("step: " + FormatNumber(step) + " over a window of " +
                           FormatNumber(window_end - window_begin) + " makes more than " +
                           std::to_string(kMaxSamples) + " samples");
  }
  if (!(time_tolerance > 0.0) || !std::isfinite(time_tolerance)) {
    return InvalidArgument("time_tolerance: must be positive and finite (got " +
                           FormatNumber(time_tolerance) + ")");
  }
  if (max_refine_evaluations < 0) {
    return InvalidArgument("max_refine_evaluations: must be at least 0 (got " +
                           std::to_string(max_refine_evaluations) + ")");
  }
  if (refine_candidates < 1) {
    return InvalidArgument("refine_candidates: must be at least 1 (got " +
                           std::to_string(refine_candidates) + ")");
  }
  if (!samples_are_candidates && max_refine_evaluations < 1) {
    return InvalidArgument(
        "max_refine_evaluations: must be at least 1 when samples_are_candidates is false (got 0)");
  }
  return OkStatus();
}

Result<DepartureResult> OptimizeDeparture(const DepartureEvaluator& sample,
                                          const DepartureEvaluator& refine,
                                          const DepartureOptions& options, ThreadPool* pool,
                                          const DepartureProgressCallback& progress,
                                          const StopCondition& stop) {
  RETURN_IF_ERROR(options.Validate());
  if (!sample) return InvalidArgument("sample: the evaluator must be set");
  if (!refine) return InvalidArgument("refine: the evaluator must be set");

  // Step 1: the samples, spread over the pool and this thread.
  const std::vector<double> times = SampleTimes(options);
  const int count = static_cast<int>(times.size());
  DepartureResult result;
  result.samples.resize(times.size());
  Recorder recorder(progress, stop, result);
  recorder.SetPlanned(count + options.max_refine_evaluations);
  ParallelFor(count, pool, [&](int i) {
    return recorder.Evaluate(sample, times[Index(i)], DepartureStage::kSampling, i).has_value();
  });
  result.samples_planned = count;
  if (recorder.Stopped()) {
    // Cut short while sampling: the samples done, and no curve (one through an unsampled gap would
    // be made up).
    std::vector<DepartureSample> done;
    for (std::size_t i = 0; i < result.samples.size(); ++i) {
      if (recorder.Sampled(i)) done.push_back(result.samples[i]);
    }
    result.samples = std::move(done);
    return Stopped(std::move(result), DepartureStage::kSampling, options, stop);
  }
  RETURN_IF_ERROR(recorder.status());

  std::vector<std::optional<double>> travel_times;
  travel_times.reserve(times.size());
  for (const DepartureSample& s : result.samples) travel_times.push_back(s.travel_time);
  if (std::none_of(travel_times.begin(), travel_times.end(), [](const auto& t) { return t; })) {
    return NotFound("no departure in [" + FormatNumber(options.window_begin) + ", " +
                    FormatNumber(options.window_end) +
                    "] is feasible: every sample is excluded: " + ExcludedSummary(result.samples));
  }

  // Step 2: the interpolant and the brackets of its lowest minima.
  const TravelTimeCurve curve(times, travel_times);
  result.interpolant = curve.Plot(kPlotPointsPerInterval);
  std::vector<Refinement> refinements = PlanRefinements(curve, times, options);
  int budget = 0;
  for (const Refinement& r : refinements) budget += r.budget;
  recorder.SetPlanned(count + budget);

  // Step 3: one Brent per bracket, brackets in parallel.
  std::map<double, double> cached;  // feasible sample times -> travel time, when comparable
  double worst = 0.0;
  for (const DepartureSample& s : result.samples) {
    if (!s.travel_time) continue;
    worst = std::max(worst, *s.travel_time);
    if (options.samples_are_candidates) cached.emplace(s.depart_time, *s.travel_time);
  }
  const double excluded_penalty = 2.0 * worst + 1.0;
  ParallelFor(static_cast<int>(refinements.size()), pool, [&](int i) {
    Refinement& r = refinements[Index(i)];
    if (r.bracket.hi - r.bracket.lo <= options.time_tolerance) {  // only when !samples_are_...
      const double middle = 0.5 * (r.bracket.lo + r.bracket.hi);
      ++r.bracket.evaluations;
      return recorder.Evaluate(refine, middle, DepartureStage::kRefining, -1).has_value();
    }
    return RunBrent(r, options.time_tolerance, cached, excluded_penalty, refine, recorder);
  });
  for (const Refinement& r : refinements) result.brackets.push_back(r.bracket);
  if (recorder.Stopped()) {
    return Stopped(std::move(result), DepartureStage::kRefining, options, stop);
  }
  RETURN_IF_ERROR(recorder.status());

  const std::optional<std::pair<double, double>> best =
      Best(result, options.samples_are_candidates);
  if (!best) {
    return NotFound("no refined departure is feasible: " + ExcludedSummary(result.refinements));
  }
  result.best_travel_time = best->first;
  result.best_depart_time = best->second;
  return result;
}

}  // namespace zermelo::core
