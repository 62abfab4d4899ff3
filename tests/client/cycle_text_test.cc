#include "client/cycle_text.h"

#include <cstdint>
#include <string>

#include <google/protobuf/util/time_util.h>
#include <gtest/gtest.h>

#include "client/forecast_text.h"
#include "client/json_output.h"
#include "client/plan_table.h"

namespace zermelo::client {
namespace {

using google::protobuf::util::TimeUtil;

constexpr double kMinute = 60.0;
constexpr double kHour = 3600.0;
constexpr double kDay = 86400.0;

TEST(FormatAge, LargestTwoWholeUnits) {
  EXPECT_EQ(FormatAge(2 * kDay + 3 * kHour + 59 * kMinute), "2d 3h");
  EXPECT_EQ(FormatAge(5 * kHour + 12 * kMinute + 30.0), "5h 12min");
  EXPECT_EQ(FormatAge(42 * kMinute), "42min");
  EXPECT_EQ(FormatAge(59.0), "<1min");
  EXPECT_EQ(FormatAge(0.0), "<1min");
  EXPECT_EQ(FormatAge(kDay), "1d 0h");
  EXPECT_EQ(FormatAge(-3 * kHour), "in 3h 0min");  // a clock behind the producer's
}

// The Arctic-20km run of 2016-02-01T12Z seen on 2026-12-22T11:00Z: ten years, printed in days.
TEST(FormatAge, YearsOldCyclesInDays) {
  const double reference = 1454328000.0;         // 2016-02-01T12:00:00Z
  const double now = 1797937200.0;               // 2026-12-22T11:00:00Z
  const double days = (now - reference) / kDay;  // 3976.958...
  EXPECT_EQ(FormatAge(now - reference), std::to_string(static_cast<std::int64_t>(days)) + "d 23h");
}

v1::ListForecastsResponse TwoForecasts() {
  v1::ListForecastsResponse list;
  v1::Forecast* arctic = list.add_forecasts();
  arctic->set_id("arctic");
  arctic->set_loaded(true);
  *arctic->mutable_cycle()->mutable_reference_time() = TimeUtil::SecondsToTimestamp(1454328000);
  arctic->mutable_cycle()->set_source(v1::REFERENCE_TIME_SOURCE_CF_VARIABLE);
  arctic->mutable_cycle()->set_source_detail("variable forecast_reference_time");
  v1::Forecast* nordic = list.add_forecasts();
  nordic->set_id("nordic");
  nordic->set_loaded(true);
  nordic->mutable_cycle()->set_source(v1::REFERENCE_TIME_SOURCE_UNSPECIFIED);
  list.add_forecasts()->set_id("not_loaded");
  return list;
}

TEST(ForecastList, ShowsEachCycleAndItsAge) {
  const double now = 1454328000.0 + 2 * kDay + 3 * kHour;
  const std::string text = FormatForecastList(TwoForecasts(), TableForm::kCsv, now);
  EXPECT_NE(text.find("cycle (UTC),age"), std::string::npos) << text;
  EXPECT_NE(text.find("arctic,"), std::string::npos) << text;
  EXPECT_NE(text.find(",2016-02-01T12:00:00Z,2d 3h,"), std::string::npos) << text;
  EXPECT_NE(text.find("nordic,"), std::string::npos) << text;
  EXPECT_NE(text.find(",unknown,,"), std::string::npos) << text;
}

TEST(ForecastListJson, AddsTheAgeBesideEachKnownReferenceTime) {
  const double now = 1454328000.0 + 5 * kHour;
  nlohmann::json document = MessageToJson(TwoForecasts());
  AddCycleAges(document, now);
  const nlohmann::json& arctic = document["forecasts"][0]["cycle"];
  EXPECT_EQ(arctic["reference_time"], "2016-02-01T12:00:00Z");
  EXPECT_EQ(arctic["age_s"], 5 * kHour);
  EXPECT_EQ(arctic["age"], "5h 0min");
  EXPECT_FALSE(document["forecasts"][1]["cycle"].contains("age_s"));
  EXPECT_FALSE(document["forecasts"][2].contains("cycle"));
}

TEST(PlanText, NamesTheCycleUsed) {
  v1::PlanResult result;
  result.set_outcome(v1::OUTCOME_REACHED);
  v1::ForecastCycle* cycle = result.mutable_plan()->mutable_forecast_cycle();
  *cycle->mutable_reference_time() = TimeUtil::SecondsToTimestamp(1454328000);
  cycle->set_source_detail("variable forecast_reference_time");
  EXPECT_NE(FormatPlanResult(result).find(
                "forecast cycle: 2016-02-01T12:00:00Z (variable forecast_reference_time)\n"),
            std::string::npos);
  EXPECT_EQ(PlanJson(result, result, {})["forecast_reference_utc"], "2016-02-01T12:00:00Z");
  cycle->clear_reference_time();
  EXPECT_NE(FormatPlanResult(result).find("forecast cycle: unknown"), std::string::npos);
  EXPECT_TRUE(PlanJson(result, result, {})["forecast_reference_utc"].is_null());
}

}  // namespace
}  // namespace zermelo::client
