#include "core/departure/departure_search.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <future>
#include <limits>
#include <numbers>
#include <stop_token>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace zermelo::core {
namespace {

// 20 + 2 cos t + 0.05 t: local minima where sin t = 0.025 and cos t < 0, i.e. at
// pi - asin(0.025) + 2 pi k, each 0.05 x 2 pi = 0.31 higher than the one before.
double TwoWells(double t) {
  return 20.0 + 2.0 * std::cos(t) + 0.05 * t;
}
const double kFirstWell = std::numbers::pi - std::asin(0.025);
const double kSecondWell = kFirstWell + 2.0 * std::numbers::pi;

DepartureEvaluator FromFunction(double (*f)(double), std::atomic<int>* calls = nullptr) {
  return [f, calls](double t, const StopCondition& /*stop*/) -> Result<DepartureEvaluation> {
    if (calls != nullptr) ++*calls;
    return DepartureEvaluation::Reached(f(t));
  };
}

DepartureOptions TwoWellsOptions() {
  DepartureOptions options;
  options.window_begin = 0.0;
  options.window_end = 12.0;
  options.step = 1.0;
  options.time_tolerance = 1e-3;
  return options;
}

TEST(DepartureSearchTest, FindsTheDeeperOfTwoMinima) {
  std::atomic<int> calls{0};
  const DepartureEvaluator f = FromFunction(TwoWells, &calls);
  const Result<DepartureResult> result = OptimizeDeparture(f, f, TwoWellsOptions(), nullptr);
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  EXPECT_NEAR(result->best_depart_time, kFirstWell, 2e-3);
  EXPECT_NEAR(result->best_travel_time, TwoWells(kFirstWell), 1e-6);
  EXPECT_GE(result->best_travel_time, TwoWells(kFirstWell));
  ASSERT_EQ(result->samples.size(), 13U);
  for (std::size_t i = 0; i < result->samples.size(); ++i) {
    EXPECT_DOUBLE_EQ(result->samples[i].depart_time, static_cast<double>(i));
  }
  // Both wells got a bracket, the deeper first, each containing its analytic minimum.
  ASSERT_EQ(result->brackets.size(), 2U);
  EXPECT_LE(result->brackets[0].lo, kFirstWell);
  EXPECT_GE(result->brackets[0].hi, kFirstWell);
  EXPECT_LE(result->brackets[1].lo, kSecondWell);
  EXPECT_GE(result->brackets[1].hi, kSecondWell);
  EXPECT_LE(static_cast<int>(result->refinements.size()), TwoWellsOptions().max_refine_evaluations);
  EXPECT_EQ(result->searches, calls.load());
  EXPECT_EQ(result->searches,
            static_cast<int>(result->samples.size() + result->refinements.size()));
  // The interpolant passes through the samples.
  for (const DepartureSample& s : result->samples) {
    const auto at = std::find_if(result->interpolant.begin(), result->interpolant.end(),
                                 [&](const auto& p) { return p.first == s.depart_time; });
    ASSERT_NE(at, result->interpolant.end());
    EXPECT_NEAR(at->second, *s.travel_time, 1e-12);
  }
}

TEST(DepartureSearchTest, OneCandidateStillFindsTheGlobalMinimum) {
  const DepartureEvaluator f = FromFunction(TwoWells);
  DepartureOptions options = TwoWellsOptions();
  options.refine_candidates = 1;
  const Result<DepartureResult> result = OptimizeDeparture(f, f, options, nullptr);
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  EXPECT_EQ(result->brackets.size(), 1U);
  EXPECT_NEAR(result->best_depart_time, kFirstWell, 2e-3);
}

double RisingFromTwo(double t) {
  return 3.0 + (t - 1.0) * (t - 1.0);
}
double FallingToSeven(double t) {
  return 3.0 + 0.2 * (8.0 - t) + 0.05 * std::sin(3.0 * t);  // slope -0.2 +- 0.15: always falling
}

TEST(DepartureSearchTest, FindsAMinimumAtEitherEdgeOfTheWindow) {
  DepartureOptions options;
  options.window_begin = 2.0;
  options.window_end = 7.0;
  options.step = 1.0;
  const DepartureEvaluator rising = FromFunction(RisingFromTwo);
  const Result<DepartureResult> left = OptimizeDeparture(rising, rising, options, nullptr);
  ASSERT_TRUE(left.ok()) << left.status().ToString();
  EXPECT_DOUBLE_EQ(left->best_depart_time, 2.0);
  EXPECT_DOUBLE_EQ(left->best_travel_time, RisingFromTwo(2.0));

  const DepartureEvaluator falling = FromFunction(FallingToSeven);
  const Result<DepartureResult> right = OptimizeDeparture(falling, falling, options, nullptr);
  ASSERT_TRUE(right.ok()) << right.status().ToString();
  EXPECT_DOUBLE_EQ(right->best_depart_time, 7.0);
  EXPECT_DOUBLE_EQ(right->best_travel_time, FallingToSeven(7.0));
  for (const DepartureSample& s : right->refinements) {
    EXPECT_GE(s.depart_time, 2.0);
    EXPECT_LE(s.depart_time, 7.0);
  }
}

TEST(DepartureSearchTest, RefinesWithFewerThanFourSamples) {
  DepartureOptions options;
  options.window_begin = 0.0;
  options.window_end = 2.0;
  options.step = 1.0;
  const DepartureEvaluator f = FromFunction([](double t) { return 1.0 + (t - 1.3) * (t - 1.3); });
  const Result<DepartureResult> result = OptimizeDeparture(f, f, options, nullptr);
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  EXPECT_EQ(result->samples.size(), 3U);
  EXPECT_NEAR(result->best_depart_time, 1.3, 2e-3);
}

// The two wells, with departures in [2.5, 4] excluded: that stretch hides the deeper well, so
// the best feasible departure is the second well.
Result<DepartureEvaluation> TwoWellsWithAGap(double t, const StopCondition& /*stop*/) {
  if (t >= 2.5 && t <= 4.0) return DepartureEvaluation::Excluded("goal unreachable");
  return DepartureEvaluation::Reached(TwoWells(t));
}

TEST(DepartureSearchTest, DoesNotInterpolateAcrossExcludedSamples) {
  const DepartureEvaluator f = TwoWellsWithAGap;
  const Result<DepartureResult> result = OptimizeDeparture(f, f, TwoWellsOptions(), nullptr);
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  EXPECT_NEAR(result->best_depart_time, kSecondWell, 2e-3);
  // The samples at 3 and 4 are listed, excluded, with their reason.
  ASSERT_EQ(result->samples.size(), 13U);
  for (int i : {3, 4}) {
    const DepartureSample& s = result->samples[static_cast<std::size_t>(i)];
    EXPECT_FALSE(s.travel_time.has_value()) << i;
    EXPECT_EQ(s.excluded_reason, "goal unreachable") << i;
  }
  EXPECT_TRUE(result->samples[2].excluded_reason.empty());
  // Neither the curve nor Brent goes between the feasible samples 2 and 5.
  for (const auto& [t, value] : result->interpolant) EXPECT_FALSE(t > 2.0 && t < 5.0) << t;
  for (const DepartureSample& s : result->refinements) {
    EXPECT_FALSE(s.depart_time > 2.0 && s.depart_time < 5.0) << s.depart_time;
  }
}

TEST(DepartureSearchTest, NotFoundWhenEverySampleIsExcluded) {
  const DepartureEvaluator f = [](double t, const StopCondition& /*stop*/) {
    return Result<DepartureEvaluation>(DepartureEvaluation::Excluded(
        t < 5.0 ? "goal unreachable" : "runs past the forecast's end"));
  };
  const Result<DepartureResult> result = OptimizeDeparture(f, f, TwoWellsOptions(), nullptr);
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.status().code(), StatusCode::kNotFound);
  const std::string& message = result.status().message();
  EXPECT_NE(message.find("goal unreachable (5, first at 0)"), std::string::npos) << message;
  EXPECT_NE(message.find("runs past the forecast's end (8, first at 5)"), std::string::npos)
      << message;
}

TEST(DepartureSearchTest, ReportsProgressOncePerEvaluation) {
  ThreadPool pool(2);
  std::vector<DepartureProgress> seen;  // the callback is serialised: no lock needed
  const DepartureEvaluator f = FromFunction(TwoWells);
  const Result<DepartureResult> result = OptimizeDeparture(
      f, f, TwoWellsOptions(), &pool, [&](const DepartureProgress& p) { seen.push_back(p); });
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  ASSERT_EQ(static_cast<int>(seen.size()), result->searches);
  const std::size_t samples = result->samples.size();
  for (std::size_t i = 0; i < seen.size(); ++i) {
    EXPECT_EQ(seen[i].evaluations_done, static_cast<int>(i) + 1);
    EXPECT_LE(seen[i].evaluations_done, seen[i].evaluations_planned);
    EXPECT_EQ(seen[i].stage, i < samples ? DepartureStage::kSampling : DepartureStage::kRefining);
    EXPECT_TRUE(seen[i].sample.travel_time.has_value());
  }
}

TEST(DepartureSearchTest, SameAnswerOnTwoThreadsAsOnOne) {
  const DepartureEvaluator f = TwoWellsWithAGap;
  const Result<DepartureResult> alone = OptimizeDeparture(f, f, TwoWellsOptions(), nullptr);
  ThreadPool pool(2);
  const Result<DepartureResult> pooled = OptimizeDeparture(f, f, TwoWellsOptions(), &pool);
  ASSERT_TRUE(alone.ok() && pooled.ok());
  EXPECT_EQ(alone->best_depart_time, pooled->best_depart_time);
  EXPECT_EQ(alone->best_travel_time, pooled->best_travel_time);
  EXPECT_EQ(alone->searches, pooled->searches);
  ASSERT_EQ(alone->samples.size(), pooled->samples.size());
  for (std::size_t i = 0; i < alone->samples.size(); ++i) {
    EXPECT_EQ(alone->samples[i].travel_time, pooled->samples[i].travel_time);
  }
  // The brackets run concurrently, so only the set of refinement times must agree.
  const auto times = [](const DepartureResult& r) {
    std::vector<double> t;
    t.reserve(r.refinements.size());
    for (const DepartureSample& s : r.refinements) t.push_back(s.depart_time);
    std::sort(t.begin(), t.end());
    return t;
  };
  EXPECT_EQ(times(*alone), times(*pooled));
}

TEST(DepartureSearchTest, FinishesWhenCalledFromTheOnlyPoolThread) {
  ThreadPool pool(1);
  std::promise<Result<DepartureResult>> done;
  const DepartureEvaluator f = FromFunction(TwoWells);
  pool.Submit([&] { done.set_value(OptimizeDeparture(f, f, TwoWellsOptions(), &pool)); });
  std::future<Result<DepartureResult>> result = done.get_future();
  ASSERT_EQ(result.wait_for(std::chrono::seconds(20)), std::future_status::ready);
  const Result<DepartureResult> r = result.get();
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_NEAR(r->best_depart_time, kFirstWell, 2e-3);
}

// Cut short while sampling: the best of the samples done, those samples only, and no curve.
TEST(DepartureSearchTest, AStopWhileSamplingKeepsTheBestSampleSoFar) {
  std::stop_source source;
  std::atomic<int> calls{0};
  const DepartureEvaluator f = [&](double t, const StopCondition& /*stop*/) {
    if (++calls == 3) source.request_stop();
    return Result<DepartureEvaluation>(DepartureEvaluation::Reached(TwoWells(t)));
  };
  ThreadPool pool(2);
  const Result<DepartureResult> result =
      OptimizeDeparture(f, f, TwoWellsOptions(), &pool, {}, StopCondition(source.get_token()));
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  EXPECT_EQ(result->termination, Termination::kCancelled);
  EXPECT_EQ(result->termination_stage, DepartureStage::kSampling);
  EXPECT_LT(calls.load(), 13);                                        // it did not go on sampling
  ASSERT_EQ(static_cast<int>(result->samples.size()), calls.load());  // the ones done
  EXPECT_LT(static_cast<int>(result->samples.size()), result->samples_planned);
  EXPECT_TRUE(result->interpolant.empty());
  EXPECT_TRUE(result->refinements.empty());
  double best = std::numeric_limits<double>::infinity();
  for (const DepartureSample& s : result->samples) {
    ASSERT_TRUE(s.travel_time.has_value());
    EXPECT_EQ(*s.travel_time, TwoWells(s.depart_time));  // a sample that was evaluated
    best = std::min(best, *s.travel_time);
  }
  EXPECT_EQ(result->best_travel_time, best);
  EXPECT_EQ(TwoWells(result->best_depart_time), best);

  // Stopped before any evaluation: nothing usable, a status.
  const Result<DepartureResult> late = OptimizeDeparture(
      f, f, TwoWellsOptions(), nullptr, {},
      StopCondition::WithDeadline(StopCondition::Clock::now() - std::chrono::seconds(1)));
  ASSERT_FALSE(late.ok());
  EXPECT_EQ(late.status().code(), StatusCode::kDeadlineExceeded);
}

// Cut short in Brent's step: every sample and the curve stay, the best is the best evaluated.
TEST(DepartureSearchTest, AStopWhileRefiningKeepsTheCurve) {
  std::stop_source source;
  const DepartureEvaluator sample = [](double t, const StopCondition& /*stop*/) {
    return Result<DepartureEvaluation>(DepartureEvaluation::Reached(TwoWells(t)));
  };
  int refinements = 0;
  const DepartureEvaluator refine = [&](double t, const StopCondition& /*stop*/) {
    if (++refinements == 2) source.request_stop();
    return Result<DepartureEvaluation>(DepartureEvaluation::Reached(TwoWells(t)));
  };
  const DepartureOptions options = TwoWellsOptions();
  const Result<DepartureResult> result =
      OptimizeDeparture(sample, refine, options, nullptr, {}, StopCondition(source.get_token()));
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  EXPECT_EQ(result->termination, Termination::kCancelled);
  EXPECT_EQ(result->termination_stage, DepartureStage::kRefining);
  EXPECT_EQ(static_cast<int>(result->samples.size()), result->samples_planned);
  EXPECT_FALSE(result->interpolant.empty());
  EXPECT_EQ(refinements, 2);
  double best = std::numeric_limits<double>::infinity();
  for (const DepartureSample& s : result->samples) best = std::min(best, *s.travel_time);
  for (const DepartureSample& s : result->refinements) best = std::min(best, *s.travel_time);
  EXPECT_EQ(result->best_travel_time, best);
}

TEST(DepartureSearchTest, AnEvaluatorErrorAbortsTheSearch) {
  const DepartureEvaluator f = [](double t, const StopCondition& /*stop*/) {
    if (t > 6.5) return Result<DepartureEvaluation>(OutOfRange("t: past the field's span"));
    return Result<DepartureEvaluation>(DepartureEvaluation::Reached(TwoWells(t)));
  };
  const Result<DepartureResult> result = OptimizeDeparture(f, f, TwoWellsOptions(), nullptr);
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.status().code(), StatusCode::kOutOfRange);
  EXPECT_EQ(result.status().message(), "t: past the field's span");

  const DepartureEvaluator nan = FromFunction([](double /*t*/) { return std::nan(""); });
  const Result<DepartureResult> bad = OptimizeDeparture(nan, nan, TwoWellsOptions(), nullptr);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.status().code(), StatusCode::kInvalidArgument);
}

TEST(DepartureSearchTest, ValidateNamesTheField) {
  const auto message_of = [](void (*edit)(DepartureOptions&)) {
    DepartureOptions options = TwoWellsOptions();
    edit(options);
    const Status status = options.Validate();
    EXPECT_EQ(status.code(), StatusCode::kInvalidArgument);
    return status.message();
  };
  EXPECT_TRUE(TwoWellsOptions().Validate().ok());
  EXPECT_EQ(message_of([](DepartureOptions& o) {
              o.window_begin = std::nan("");
            }).rfind("window_begin: ", 0),
            0U);
  EXPECT_EQ(message_of([](DepartureOptions& o) { o.window_end = -1.0; }),
            "window_end: must be at least window_begin (got -1 < 0)");
  EXPECT_EQ(message_of([](DepartureOptions& o) { o.step = 0.0; }).rfind("step: ", 0), 0U);
  EXPECT_EQ(message_of([](DepartureOptions& o) { o.step = 1e-6; }).rfind("step: ", 0), 0U);
  EXPECT_EQ(
      message_of([](DepartureOptions& o) { o.time_tolerance = -1.0; }).rfind("time_tolerance: ", 0),
      0U);
  EXPECT_EQ(message_of([](DepartureOptions& o) { o.max_refine_evaluations = -1; }),
            "max_refine_evaluations: must be at least 0 (got -1)");
  EXPECT_EQ(message_of([](DepartureOptions& o) { o.refine_candidates = 0; }),
            "refine_candidates: must be at least 1 (got 0)");
  // OptimizeDeparture checks them first and needs both evaluators.
  DepartureOptions bad = TwoWellsOptions();
  bad.step = -1.0;
  const DepartureEvaluator f = FromFunction(TwoWells);
  EXPECT_EQ(OptimizeDeparture(f, f, bad, nullptr).status().code(), StatusCode::kInvalidArgument);
  const Result<DepartureResult> missing =
      OptimizeDeparture(f, DepartureEvaluator{}, TwoWellsOptions(), nullptr);
  EXPECT_EQ(missing.status().message().rfind("refine: ", 0), 0U);
}

TEST(DepartureSearchTest, CoarseSamplesOnlyPlaceTheBrackets) {
  // `sample` is off by a constant (a coarser planner); only `refine`'s times may win.
  const DepartureEvaluator coarse = FromFunction([](double t) { return TwoWells(t) - 1.0; });
  const DepartureEvaluator fine = FromFunction(TwoWells);
  DepartureOptions options = TwoWellsOptions();
  options.samples_are_candidates = false;
  const Result<DepartureResult> result = OptimizeDeparture(coarse, fine, options, nullptr);
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  EXPECT_NEAR(result->best_depart_time, kFirstWell, 2e-3);
  EXPECT_GE(result->best_travel_time, TwoWells(kFirstWell));
  EXPECT_NEAR(result->best_travel_time, TwoWells(kFirstWell), 1e-6);
}

}  // namespace
}  // namespace zermelo::core
