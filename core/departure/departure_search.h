// The optimal departure time (paper section 5): sample the travel time over a window of departure
// times, interpolate the samples with an Akima curve, bracket the curve's lowest minima and refine
// each bracket with Brent's method.
//
// Generic over an evaluator: each evaluation is, in real use, a full search from the departure
// time, so this file knows nothing of graphs or fields. All work runs on the caller's ThreadPool
// and on the calling thread (which always takes work too, so a call from a pool task cannot
// deadlock). Sampling is spread sample by sample; Brent is sequential, so the refinement runs one
// Brent per candidate bracket, `refine_candidates` of them at once, which also guards against a
// minimum the coarse curve ranked wrongly.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/common/status.h"
#include "core/common/stop_condition.h"
#include "core/common/termination.h"
#include "core/common/thread_pool.h"

namespace zermelo::core {

// One evaluation: a travel time, or no time and why the departure is excluded (unreachable, would
// run past the forecast's end, ...). Errors (a non-OK Result) abort the whole departure search.
struct DepartureEvaluation {
  std::optional<double> travel_time;  // finite and >= 0 when set
  std::string excluded_reason;        // set when travel_time is empty

  static DepartureEvaluation Reached(double travel_time) { return {travel_time, {}}; }
  static DepartureEvaluation Excluded(std::string reason) { return {{}, std::move(reason)}; }
};
// Must be safe to call from several threads at once.
using DepartureEvaluator =
    std::function<Result<DepartureEvaluation>(double depart_time, const StopCondition& stop)>;

struct DepartureOptions {
  double window_begin = 0.0;        // earliest departure
  double window_end = 0.0;          // latest departure, >= window_begin
  double step = 1.0;                // spacing of the samples, > 0; the last interval may be shorter
  double time_tolerance = 1e-3;     // Brent's absolute tolerance on the departure time, > 0
  int max_refine_evaluations = 40;  // Brent's evaluations budget (all brackets together), >= 0
  // Brackets refined (concurrently): the lowest distinct local minima of the interpolant, >= 1.
  int refine_candidates = 2;
  // Whether the samples compete with Brent's evaluations for the best departure, and serve
  // Brent when it asks for a sample's own time. True when `sample` and `refine` run the same
  // planner; false when `sample` is coarser (then only `refine`'s times are comparable, and
  // max_refine_evaluations must be >= 1).
  bool samples_are_candidates = true;

  static constexpr int kMaxSamples = 100000;
  Status Validate() const;  // INVALID_ARGUMENT naming the field
};

struct DepartureSample {
  double depart_time = 0.0;
  std::optional<double> travel_time;
  std::string excluded_reason;
};

enum class DepartureStage { kSampling, kRefining };

struct DepartureProgress {
  DepartureStage stage = DepartureStage::kSampling;
  int evaluations_done = 0;     // 1, 2, 3, ... over the whole search
  int evaluations_planned = 0;  // samples plus the refinement budget: an upper bound
  DepartureSample sample;       // the evaluation just made
};
// Called after every evaluation, never concurrently with itself (serialised by the search).
using DepartureProgressCallback = std::function<void(const DepartureProgress&)>;

// One refined bracket, for diagnostics and plots.
struct DepartureBracket {
  double lo = 0.0;  // departure times bounding Brent
  double hi = 0.0;
  double interpolant_depart_time = 0.0;  // where the interpolant has its local minimum
  double interpolant_travel_time = 0.0;  // and its value there
  int evaluations = 0;                   // evaluations Brent made (sample times reused excluded)
};

struct DepartureResult {
  double best_depart_time = 0.0;
  double best_travel_time = 0.0;
  std::vector<DepartureSample> samples;  // the sampling step, in time order, excluded ones included
  std::vector<DepartureSample> refinements;  // Brent's evaluations, in the order made
  // (depart, travel time) of the Akima curve on a fine grid, for plots; the curve stops at an
  // excluded sample, so consecutive points more than a sample step apart belong to different runs.
  std::vector<std::pair<double, double>> interpolant;
  std::vector<DepartureBracket> brackets;  // the brackets refined, best interpolant value first
  int searches = 0;                        // evaluations made in all
  int samples_planned = 0;                 // the window's samples; more than `samples` when cut
  // kDeadline / kCancelled when `stop` cut the search short in `termination_stage`.
  Termination termination = Termination::kCompleted;
  DepartureStage termination_stage = DepartureStage::kRefining;
};

// Samples the travel time over the window with `sample` (in parallel on `pool`, or on the calling
// thread when pool is null), builds the Akima interpolant of the feasible samples, finds the
// interval of its global minimum, and refines there with Brent's method calling `refine` (which
// may use a finer graph than `sample`). The best departure is the lowest travel time evaluated
// (samples included when samples_are_candidates), so it is never worse than a sample; ties go to
// the earlier departure. A minimum at the window's edge is found by Brent converging to the edge
// and by the edge's own sample. NOT_FOUND when every sample is excluded (the message lists why).
// When `stop` fires it returns the best evaluation so far (`termination` says so): cut short while
// sampling, `samples` holds only the samples done and there is no interpolant (a curve across
// unsampled gaps would be made up); cut short in Brent's step, the curve and brackets stay. A
// coarser sample is the best then only when no refinement is feasible. CANCELLED /
// DEADLINE_EXCEEDED when it fires before any feasible evaluation; INVALID_ARGUMENT for bad options,
// a missing evaluator or a non-finite or negative travel time; an evaluator's error as it is;
// INTERNAL when an evaluator throws.
Result<DepartureResult> OptimizeDeparture(const DepartureEvaluator& sample,
                                          const DepartureEvaluator& refine,
                                          const DepartureOptions& options, ThreadPool* pool,
                                          const DepartureProgressCallback& progress = {},
                                          const StopCondition& stop = {});

}  // namespace zermelo::core
