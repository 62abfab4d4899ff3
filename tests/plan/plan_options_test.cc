#include "plan/plan_options.h"

#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace zermelo::plan {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

PlanFlags JetFlags() {
  PlanFlags flags;
  flags.start = "1.2,-2";
  flags.goal = "8.8,2";
  return flags;
}

// The message of the error BuildPlanSetup returns for `flags` (empty when it succeeds).
std::string SetupError(const PlanFlags& flags) {
  const core::Result<PlanSetup> setup = BuildPlanSetup(flags);
  return setup.ok() ? std::string() : setup.status().message();
}

TEST(ParsePointTest, AcceptsTwoFiniteNumbers) {
  const std::optional<core::Vec2> p = ParsePoint("1.2,-2e-1");
  ASSERT_TRUE(p.has_value());
  EXPECT_DOUBLE_EQ(p->x(), 1.2);
  EXPECT_DOUBLE_EQ(p->y(), -0.2);
  EXPECT_TRUE(ParsePoint("0,0").has_value());
  EXPECT_TRUE(ParsePoint("-1,10").has_value());
}

TEST(ParsePointTest, RejectsMalformedText) {
  for (const char* text : {"", ",", "1", "1,", ",2", "1,2,3", "1;2", " 1,2", "1,2 ", "1 ,2", "a,b",
                           "1x,2", "0x1,2", "1,,2"}) {
    EXPECT_FALSE(ParsePoint(text).has_value()) << "'" << text << "'";
  }
}

TEST(ParsePointTest, RejectsNonFiniteNumbers) {
  for (const char* text : {"nan,0", "0,nan", "inf,0", "-inf,0", "infinity,0", "1e400,0"}) {
    EXPECT_FALSE(ParsePoint(text).has_value()) << text;
  }
}

TEST(ParseFiniteNumberTest, NeedsTheWholeText) {
  EXPECT_EQ(ParseFiniteNumber("0.4"), 0.4);
  EXPECT_EQ(ParseFiniteNumber("-3"), -3.0);
  EXPECT_FALSE(ParseFiniteNumber("0.4s").has_value());
  EXPECT_FALSE(ParseFiniteNumber("").has_value());
  EXPECT_FALSE(ParseFiniteNumber("NaN").has_value());
}

TEST(ParseIntTest, RejectsFractionsAndJunk) {
  EXPECT_EQ(ParseInt("3"), 3);
  EXPECT_FALSE(ParseInt("3.0").has_value());
  EXPECT_FALSE(ParseInt("3a").has_value());
  EXPECT_FALSE(ParseInt("99999999999").has_value());
}

TEST(FormatNumberTest, IsShortest) {
  EXPECT_EQ(FormatNumber(10.0), "10");
  EXPECT_EQ(FormatNumber(-1.0), "-1");
  EXPECT_EQ(FormatNumber(0.4), "0.4");
}

TEST(MakeFieldTest, KnowsJetUniformAndShear) {
  for (const char* spec : {"jet", "uniform:0.1,-0.2", "shear:0,0.05"}) {
    const auto field = MakeField(spec);
    ASSERT_TRUE(field.ok()) << spec << ": " << field.status().message();
    EXPECT_DOUBLE_EQ((*field)->Domain().max.x(), 10.0) << spec;
    EXPECT_DOUBLE_EQ((*field)->Domain().min.y(), -4.0) << spec;
  }
  const auto uniform = MakeField("uniform:0.1,-0.2");
  ASSERT_TRUE(uniform.ok());
  EXPECT_DOUBLE_EQ((*uniform)->Velocity(core::Vec2(3, 1), 0.0, 2.0).y(), -0.2);
}

TEST(MakeFieldTest, RejectsUnknownOrMalformedSpecs) {
  for (const char* spec :
       {"", "jets", "uniform", "uniform:", "uniform:1", "shear:1,nan", "foo:1,2"}) {
    const auto field = MakeField(spec);
    ASSERT_FALSE(field.ok()) << spec;
    EXPECT_THAT(field.status().message(), StartsWith("--field: ")) << spec;
  }
}

TEST(BuildPlanSetupTest, BuildsTheReferenceProblem) {
  const core::Result<PlanSetup> setup = BuildPlanSetup(JetFlags());
  ASSERT_TRUE(setup.ok()) << setup.status().message();
  EXPECT_EQ(setup->problem.field, setup->field.get());
  EXPECT_EQ(setup->problem.graph, setup->graph.get());
  EXPECT_EQ(setup->graph->nx(), 26);
  EXPECT_EQ(setup->graph->ny(), 21);
  EXPECT_EQ(setup->graph->sectors(), 3);
  EXPECT_DOUBLE_EQ(setup->problem.cost.speed, 0.5);
  EXPECT_EQ(setup->options.method, core::SearchMethod::kZAStarTve);
  EXPECT_FALSE(setup->timeout_s.has_value());
}

TEST(BuildPlanSetupTest, AppliesOptionalFlags) {
  PlanFlags flags = JetFlags();
  flags.speed = "0.7";
  flags.tolerance = "1e-7";
  flags.timeout_s = "2.5";
  flags.method = "itve";
  flags.t0 = "4";
  const core::Result<PlanSetup> setup = BuildPlanSetup(flags);
  ASSERT_TRUE(setup.ok()) << setup.status().message();
  EXPECT_DOUBLE_EQ(setup->problem.cost.speed, 0.7);
  EXPECT_DOUBLE_EQ(setup->problem.cost.relative_tolerance, 1e-7);
  EXPECT_EQ(setup->timeout_s, 2.5);
  EXPECT_EQ(setup->options.method, core::SearchMethod::kItve);
  EXPECT_DOUBLE_EQ(setup->problem.depart_time, 4.0);
}

TEST(BuildPlanSetupTest, NamesTheStartOutsideTheDomain) {
  PlanFlags flags = JetFlags();
  flags.start = "-1,0";
  EXPECT_EQ(SetupError(flags), "--start: (-1, 0) is outside the field's domain [0, 10] x [-4, 4]");
}

TEST(BuildPlanSetupTest, NamesTheGoalOffTheGridsVertices) {
  PlanFlags flags = JetFlags();
  flags.grid = "0.3";
  flags.goal = "9.95,0";
  EXPECT_THAT(SetupError(flags), StartsWith("--goal: (9.95, 0) is outside the grid"));
}

struct BadFlagCase {
  const char* expected_prefix;
  void (*apply)(PlanFlags&);
};

TEST(BuildPlanSetupTest, EveryRejectionNamesItsFlag) {
  const std::vector<BadFlagCase> cases = {
      {"--start: ", [](PlanFlags& f) { f.start = "1,2,3"; }},
      {"--start: ", [](PlanFlags& f) { f.start = "nan,0"; }},
      {"--goal: ", [](PlanFlags& f) { f.goal = "1,"; }},
      {"--goal: ", [](PlanFlags& f) { f.goal = "5,4.5"; }},
      {"--field: ", [](PlanFlags& f) { f.field = "gulfstream"; }},
      {"--method: ", [](PlanFlags& f) { f.method = "dijkstra"; }},
      {"--grid: ", [](PlanFlags& f) { f.grid = "0"; }},
      {"--grid: ", [](PlanFlags& f) { f.grid = "-0.4"; }},
      {"--grid: ", [](PlanFlags& f) { f.grid = "abc"; }},
      {"--grid: ", [](PlanFlags& f) { f.grid = "1e-6"; }},  // too many vertices (core's limit)
      {"--sectors: ", [](PlanFlags& f) { f.sectors = "0"; }},
      {"--sectors: ", [](PlanFlags& f) { f.sectors = "9"; }},
      {"--sectors: ", [](PlanFlags& f) { f.sectors = "2.5"; }},
      {"--speed: ", [](PlanFlags& f) { f.speed = "0"; }},
      {"--speed: ", [](PlanFlags& f) { f.speed = "inf"; }},
      {"--t0: ", [](PlanFlags& f) { f.t0 = "nan"; }},
      {"--tolerance: ", [](PlanFlags& f) { f.tolerance = "0.5"; }},
      {"--timeout-s: ", [](PlanFlags& f) { f.timeout_s = "-1"; }},
      {"--timeout-s: ", [](PlanFlags& f) { f.timeout_s = "1e300"; }},
  };
  for (const BadFlagCase& c : cases) {
    PlanFlags flags = JetFlags();
    c.apply(flags);
    const std::string message = SetupError(flags);
    EXPECT_THAT(message, StartsWith(c.expected_prefix)) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(BuildPlanSetupTest, QuotesUserTextOnOneLine) {
  PlanFlags flags = JetFlags();
  flags.method = "a\nb";
  EXPECT_THAT(SetupError(flags), HasSubstr("'a?b'"));
}

}  // namespace
}  // namespace zermelo::plan
