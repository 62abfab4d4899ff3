#include "client/plan_table.h"

#include <algorithm>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "client/progress_bar.h"
#include "client/time_text.h"

namespace zermelo::client {
namespace {

namespace v1 = zermelo::v1;

TEST(TextTableTest, CsvQuotesCommasAndQuotesAndKeepsOneLinePerRow) {
  const std::string csv = FormatTable(
      {"id", "note"}, {{"a,b", "say \"hi\""}, {"plain", "two\nlines"}}, {}, TableForm::kCsv);
  EXPECT_EQ(csv, "id,note\n\"a,b\",\"say \"\"hi\"\"\"\nplain,two\\nlines\n");
}

TEST(DdmmTest, WritesLonLatAsSlocumFilesDo) {
  EXPECT_EQ(FormatDdmm(-124.5, false), "-12430.0000");
  EXPECT_EQ(FormatDdmm(48.25, true), "4815.0000");
  EXPECT_EQ(FormatDdmm(5.5, false), "00530.0000");
  EXPECT_EQ(FormatDdmm(-0.5, true), "-0030.0000");
  EXPECT_EQ(FormatDdmm(0.0, true), "0000.0000");
  EXPECT_EQ(FormatDdmm(-0.0000000001, true), "0000.0000");  // no "-0000.0000"
  // 59.99999' rounds up to a whole degree, never "60.0000".
  EXPECT_EQ(FormatDdmm(44.0 + 59.999999 / 60.0, true), "4500.0000");
}

v1::Time Utc(const std::string& text) {
  v1::Time time;
  *time.mutable_utc() = *ParseRfc3339(text);
  return time;
}

struct Point {
  double lon_deg;
  double lat_deg;
  std::string arrival;
  bool goal;
};

v1::PlanResult SmallPlan() {
  v1::PlanResult result;
  result.set_outcome(v1::OUTCOME_REACHED);
  v1::Plan& plan = *result.mutable_plan();
  const std::vector<Point> points = {{-124.5, 48.25, "2024-10-29T00:00:00Z", false},
                                     {-124.25, 48.5, "2024-10-29T20:00:00Z", true},
                                     {-124.0, 48.5, "2024-10-31T11:23:45Z", true}};
  for (const auto& p : points) {
    v1::Waypoint& waypoint = *plan.add_waypoints();
    waypoint.mutable_position()->mutable_geo()->set_lon_deg(p.lon_deg);
    waypoint.mutable_position()->mutable_geo()->set_lat_deg(p.lat_deg);
    *waypoint.mutable_arrival() = Utc(p.arrival);
    waypoint.set_is_goal(p.goal);
  }
  v1::Leg& first = *plan.add_legs();
  *first.mutable_duration()->mutable_duration() = ToDuration(20 * 3600);
  first.set_heading_deg(30.4);
  first.set_course_deg(35.0);
  first.set_current_east_mps(0.1);
  first.set_current_north_mps(0.0);
  v1::Leg& second = *plan.add_legs();
  *second.mutable_duration()->mutable_duration() = ToDuration(39 * 3600 + 23 * 60 + 45);
  second.set_heading_deg(359.7);
  second.set_course_deg(90.0);
  second.set_current_east_mps(0.0);
  second.set_current_north_mps(-0.2);
  *plan.mutable_depart() = Utc("2024-10-29T00:00:00Z");
  *plan.mutable_arrival() = Utc("2024-10-31T11:23:45Z");
  *plan.mutable_travel_time()->mutable_duration() =
      ToDuration(2 * 86400 + 11 * 3600 + 23 * 60 + 45);
  plan.add_warnings("the last forecast step holds from 2024-10-31T00:00:00Z");
  return result;
}

TEST(PlanTableTest, PrintsWaypointsLegsEtaAndWarnings) {
  const std::string text = FormatPlanResult(SmallPlan());
  std::cout << text;
  EXPECT_NE(text.find("lon DDMM"), std::string::npos);
  EXPECT_NE(text.find("-12430.0000"), std::string::npos);
  EXPECT_NE(text.find("4815.0000"), std::string::npos);
  EXPECT_NE(text.find("-12415.0000"), std::string::npos);
  EXPECT_NE(text.find("2024-10-29T20:00:00Z"), std::string::npos);
  EXPECT_NE(text.find("030"), std::string::npos);  // steer, rounded
  EXPECT_NE(text.find("000"), std::string::npos);  // 359.7 wraps to 000
  EXPECT_NE(text.find("0.10 m/s to 090"), std::string::npos);
  EXPECT_NE(text.find("0.20 m/s to 180"), std::string::npos);
  EXPECT_NE(text.find("20 h 0 min"), std::string::npos);
  EXPECT_NE(text.find("ETA 2024-10-31T11:23:45Z (travel 2 d 11 h 24 min, 3 waypoints)"),
            std::string::npos);
  EXPECT_NE(text.find("warning: the last forecast step holds"), std::string::npos);
  EXPECT_EQ(text.find("unreachable"), std::string::npos);
}

TEST(PlanTableTest, UnreachableGivesTheReason) {
  v1::PlanResult result;
  result.set_outcome(v1::OUTCOME_UNREACHABLE);
  result.set_reason("the goal is on land");
  EXPECT_EQ(FormatPlanResult(result), "unreachable: the goal is on land\n");
}

// An approximate plan says so first, then shows its route like any plan.
TEST(PlanTableTest, ApproximateSaysWhereItStoppedThenShowsTheRoute) {
  v1::PlanResult result = SmallPlan();
  result.set_outcome(v1::OUTCOME_APPROXIMATE);
  result.mutable_plan()->mutable_stats()->set_termination(v1::TERMINATION_CANCELLED);
  result.mutable_plan()->mutable_stats()->set_termination_stage(v1::STAGE_SMOOTHING);
  const std::string text = FormatPlanResult(result);
  EXPECT_EQ(text.rfind("APPROXIMATE: cancelled during smoothing; the route found until then "
                       "(flyable, reaching every goal)\n",
                       0),
            0U)
      << text;
  EXPECT_EQ(text.substr(text.find('\n') + 1), FormatPlanResult(SmallPlan()));
}

// A departure sweep cut short says how many of its samples were done.
TEST(PlanTableTest, ACutShortDepartureSaysHowManySamples) {
  v1::DepartureResult departure;
  *departure.mutable_best_depart() = Utc("2024-10-29T00:00:00Z");
  departure.add_samples()->mutable_travel_time()->mutable_duration()->set_seconds(3600);
  departure.set_samples_planned(9);
  departure.set_searches(1);
  *departure.mutable_plan() = SmallPlan();
  EXPECT_NE(FormatDepartureResult(departure, {}).find("cut short: 1 of 9 samples done\n"),
            std::string::npos);
}

// The departure request of a 6 h window sampled hourly on a 4 km grid, planned on 2 km.
v1::OptimizeDepartureRequest SixHourWindow() {
  v1::OptimizeDepartureRequest request;
  request.mutable_mission()->set_grid_spacing_m(2000.0);
  *request.mutable_window()->mutable_begin() = Utc("2024-10-29T00:00:00Z");
  *request.mutable_window()->mutable_end() = Utc("2024-10-29T06:00:00Z");
  request.mutable_window()->mutable_step()->mutable_duration()->set_seconds(3600);
  request.mutable_window()->set_sample_grid_spacing_m(4000.0);
  return request;
}

TEST(PlanTableTest, DepartureLinesNameTheirGrid) {
  v1::DepartureSample sample;
  *sample.mutable_depart() = Utc("2024-10-29T01:00:00Z");
  sample.mutable_travel_time()->mutable_duration()->set_seconds(3600);
  EXPECT_NE(FormatDepartureSample(sample, SixHourWindow()).find("  grid 4000 m"),
            std::string::npos);
  sample.set_refinement(true);  // Brent's evaluations fly the plan's own grid
  EXPECT_NE(FormatDepartureSample(sample, SixHourWindow()).find("(refinement)  grid 2000 m"),
            std::string::npos);
  v1::OptimizeDepartureRequest same = SixHourWindow();
  same.mutable_window()->clear_sample_grid_spacing_m();  // then the samples fly it too
  sample.set_refinement(false);
  EXPECT_NE(FormatDepartureSample(sample, same).find("grid 2000 m"), std::string::npos);
}

TEST(PlanTableTest, ABestDepartureAtTheWindowsEdgeIsWarned) {
  v1::DepartureResult departure;
  departure.set_samples_planned(0);
  *departure.mutable_plan() = SmallPlan();
  const auto warning_for = [&](const std::string& best) {
    *departure.mutable_best_depart() = Utc(best);
    const std::string text = FormatDepartureResult(departure, SixHourWindow());
    const std::size_t at = text.find("warning: the best departure is at the window's ");
    return at == std::string::npos ? std::string() : text.substr(at, text.find('\n', at) - at);
  };
  EXPECT_EQ(warning_for("2024-10-29T00:00:00Z"),
            "warning: the best departure is at the window's start: the optimum may lie outside "
            "it; widen --window to see");
  EXPECT_NE(warning_for("2024-10-29T05:55:00Z").find("window's end"), std::string::npos);
  EXPECT_EQ(warning_for("2024-10-29T03:00:00Z"), "");
  EXPECT_EQ(warning_for("2024-10-29T00:07:00Z"), "");  // more than a tenth of a step in
}

TEST(PlanTableTest, AnalyticPlanPrintsFrameAndFieldTimes) {
  v1::PlanResult result;
  result.set_outcome(v1::OUTCOME_REACHED);
  v1::Plan& plan = *result.mutable_plan();
  for (const double x : {1.2, 8.8}) {
    v1::Waypoint& waypoint = *plan.add_waypoints();
    waypoint.mutable_position()->mutable_frame()->set_x(x);
    waypoint.mutable_position()->mutable_frame()->set_y(x > 5 ? 2.0 : -2.0);
    waypoint.mutable_arrival()->set_field_time(x > 5 ? 8.5183 : 0.0);
    waypoint.set_is_goal(x > 5);
  }
  plan.add_legs()->mutable_duration()->set_field_time(8.5183);
  plan.mutable_arrival()->set_field_time(8.5183);
  plan.mutable_travel_time()->set_field_time(8.5183);
  const std::string text = FormatPlanResult(result);
  std::cout << text;
  EXPECT_NE(text.find("  x  "), std::string::npos);
  EXPECT_EQ(text.find("DDMM"), std::string::npos);
  EXPECT_NE(text.find("8.8000"), std::string::npos);
  EXPECT_NE(text.find("ETA t=8.5183 (travel 8.5183, 2 waypoints)"), std::string::npos);
}

TEST(PlanTableTest, PrintsEachStagesTravelTime) {
  v1::PlanResult result;
  result.set_outcome(v1::OUTCOME_REACHED);
  v1::Plan& plan = *result.mutable_plan();
  EXPECT_EQ(FormatStageTimesLine(plan), "");  // as searched: nothing to compare
  v1::PlanStats& stats = *plan.mutable_stats();
  stats.mutable_graph_travel_time()->set_field_time(8.6493);
  stats.mutable_smoothed_travel_time()->set_field_time(8.5725);
  EXPECT_EQ(FormatStageTimesLine(plan), "travel times: graph 8.6493, smoothed 8.5725\n");
  stats.mutable_refined_travel_time()->set_field_time(8.5245);
  stats.mutable_optimal_control_travel_time()->set_field_time(8.5181);
  stats.add_refinement_control("used");
  stats.add_refinement_control("unflyable");
  EXPECT_EQ(FormatStageTimesLine(plan),
            "travel times: graph 8.6493, smoothed 8.5725, refined 8.5245, optimal control 8.5181 "
            "(seed used,unflyable)\n");
  EXPECT_NE(FormatPlanResult(result).find("optimal control 8.5181"), std::string::npos);
}

TEST(ProgressBarTest, OneLinePerStageWhenNotATerminal) {
  std::ostringstream out;
  ProgressBar bar(out, /*terminal=*/false, /*enabled=*/true);
  v1::Progress progress;
  progress.set_stage(v1::STAGE_SEARCHING);
  progress.set_fraction(0.42);
  progress.set_settled_vertices(12345);
  bar.Update(progress);
  progress.set_fraction(0.5);
  bar.Update(progress);  // same stage: no new line
  progress.set_stage(v1::STAGE_SMOOTHING);
  bar.Update(progress);
  bar.Finish();
  const std::string text = out.str();
  EXPECT_EQ(text.find('\r'), std::string::npos);
  EXPECT_NE(text.find(" 42% searching  12345 settled"), std::string::npos);
  EXPECT_EQ(text.find("50% searching"), std::string::npos);
  EXPECT_NE(text.find("50% smoothing"), std::string::npos);
}

TEST(ProgressBarTest, TheLastFrameNamesTheLastStage) {
  v1::Progress progress;
  progress.set_stage(v1::STAGE_SMOOTHING);
  progress.set_fraction(0.5);
  progress.set_settled_vertices(7);
  std::ostringstream done;
  ProgressBar bar(done, /*terminal=*/false, /*enabled=*/true);
  bar.Update(progress);
  bar.Complete(v1::STAGE_REFINING, /*stopped=*/false);
  const std::string last_done =
      done.str().substr(done.str().rfind('\n', done.str().size() - 2) + 1);
  EXPECT_EQ(last_done.rfind("[####################] 100% refining  7 settled", 0), 0U) << last_done;
  EXPECT_NE(last_done.find("  done\n"), std::string::npos);

  std::ostringstream stopped;
  ProgressBar cut(stopped, /*terminal=*/true, /*enabled=*/true);
  cut.Update(progress);
  cut.Complete(v1::STAGE_SMOOTHING, /*stopped=*/true);
  EXPECT_NE(stopped.str().find("\r[##########..........]  50% smoothing  7 settled"),
            std::string::npos)
      << stopped.str();
  EXPECT_NE(stopped.str().find("stopped here"), std::string::npos);
  EXPECT_EQ(stopped.str().back(), '\n');

  std::ostringstream nothing;  // no progress came: no last frame either
  ProgressBar none(nothing, false, true);
  none.Complete(v1::STAGE_EXPORTING, false);
  EXPECT_TRUE(nothing.str().empty());
}

TEST(ProgressBarTest, RedrawsInPlaceOnATerminalAndIsSilentWhenDisabled) {
  std::ostringstream terminal;
  ProgressBar bar(terminal, /*terminal=*/true, /*enabled=*/true);
  v1::Progress progress;
  progress.set_stage(v1::STAGE_SEARCHING);
  bar.Update(progress);
  bar.Update(progress);
  bar.Finish();
  const std::string drawn = terminal.str();
  EXPECT_EQ(std::count(drawn.begin(), drawn.end(), '\r'), 2);
  EXPECT_EQ(drawn.back(), '\n');

  std::ostringstream quiet;
  ProgressBar silent(quiet, true, /*enabled=*/false);
  silent.Update(progress);
  silent.PrintLine("depart ...");
  silent.Finish();
  EXPECT_TRUE(quiet.str().empty());
}

}  // namespace
}  // namespace zermelo::client
