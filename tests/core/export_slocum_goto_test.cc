#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/common/safe_text.h"
#include "core/common/utc_time.h"
#include "core/formats/slocum_goto.h"
#include "tests/core/export_test_plans.h"
#include "tests/support/test_paths.h"

namespace zermelo::core {
namespace {

// The encoding keeps 1e-4 minute (0.185 m of latitude); a written waypoint reads back within half
// of that, in degrees.
constexpr double kDdmmTolDeg = 0.5e-4 / 60.0 + 1e-12;

std::string SlocumFile(const std::string& name) {
  return test_paths::SharedDataDir() + "/slocum/" + name;
}

struct Expected {
  double lon_deg;
  double lat_deg;
};

// The decoded tables of shared/data/slocum/README.md (6 decimals).
void ExpectWaypoints(const GotoList& list, const std::vector<Expected>& expected) {
  ASSERT_EQ(list.waypoints.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_NEAR(list.waypoints[k].lon_deg, expected[k].lon_deg, 5e-7) << k;
    EXPECT_NEAR(list.waypoints[k].lat_deg, expected[k].lat_deg, 5e-7) << k;
  }
}

// The lines between <start:waypoints> and <end:waypoints> that are neither blank nor comments,
// counted without the parser.
std::size_t WaypointLines(const std::string& text) {
  std::size_t count = 0;
  bool inside = false;
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(begin, end - begin);
    begin = end + 1;
    if (line == "<start:waypoints>") {
      inside = true;
    } else if (line == "<end:waypoints>") {
      inside = false;
    } else if (inside && !line.empty() && line[0] != '#') {
      ++count;
    }
  }
  return count;
}

TEST(ExportSlocumGotoTest, ReadsTheSfmcFileOffNewport) {
  const Result<GotoList> list = ReadGotoList(SlocumFile("goto_l90.ma"));
  ASSERT_TRUE(list.ok()) << list.status().ToString();
  ExpectWaypoints(*list, {{-124.102000, 44.655000},
                          {-125.129167, 44.656000},
                          {-124.837000, 44.646667},
                          {-124.544167, 44.645167}});
  EXPECT_EQ(list->num_legs_to_run, -1);
  EXPECT_EQ(list->initial_wpt, -1);
  EXPECT_EQ(list->num_waypoints, 4);
  EXPECT_FALSE(list->capture_radius_m.has_value());
  EXPECT_TRUE(list->warnings.empty());
}

TEST(ExportSlocumGotoTest, ReadsTheHandEditedNorwegianFile) {
  const Result<GotoList> list = ReadGotoList(SlocumFile("goto_l00_good.ma"));
  ASSERT_TRUE(list.ok()) << list.status().ToString();
  ExpectWaypoints(*list, {{1.635000, 62.734167},
                          {0.900000, 62.400000},
                          {1.434333, 62.069667},
                          {2.283500, 61.574833},
                          {2.750000, 61.250000},
                          {3.600000, 61.100000}});
  EXPECT_EQ(list->num_legs_to_run, -1);
  EXPECT_EQ(list->initial_wpt, -1);
  ASSERT_TRUE(list->capture_radius_m.has_value());
  EXPECT_EQ(*list->capture_radius_m, 100.0);
  ASSERT_EQ(list->b_args.size(), 6U);
  EXPECT_EQ(list->b_args[1].first, "start_when(enum)");
  EXPECT_EQ(list->b_args[1].second, 0.0);
  EXPECT_EQ(list->b_args[2].first, "list_stop_when(enum)");
  EXPECT_EQ(list->b_args[2].second, 7.0);
  EXPECT_TRUE(list->warnings.empty());
}

TEST(ExportSlocumGotoTest, RejectsFewerWaypointLinesThanNumWaypoints) {
  const std::string path = SlocumFile("goto_l00_short.ma");
  const Result<GotoList> list = ReadGotoList(path);
  ASSERT_FALSE(list.ok());
  EXPECT_EQ(list.status().code(), StatusCode::kInvalidArgument);
  const std::string& message = list.status().message();
  // Line 20 is its <end:waypoints>; num_waypoints(nodim) 6 is on line 11.
  EXPECT_EQ(message.rfind(path + ":20: ", 0), 0U) << message;
  EXPECT_NE(message.find("has 4 lines"), std::string::npos) << message;
  EXPECT_NE(message.find("num_waypoints(nodim) on line 11 is 6"), std::string::npos) << message;
}

TEST(ExportSlocumGotoTest, KeepsTheFirstNumWaypointsOfLongerListsWithAWarning) {
  // Shaped like the RU23 file the README describes: num_waypoints 5, 8 lines, a column header
  // and a commented-out waypoint inside the block, upper-case header, CRLF line ends.
  const std::string text =
      "behavior_name=Goto_list\r\n"
      "<start:b_arg>\r\n"
      "    b_arg: num_waypoints(nodim) 5\r\n"
      "b_arg: list_when_wpt_dist(m) 1000.0\r\n"
      "<end:b_arg>\r\n"
      "\r\n"
      "<start:waypoints>\r\n"
      "# LON LAT\r\n"
      "-7410.0 3900.0\r\n"  // line 9
      "#-7348.000 3917.000\r\n"
      "-7400.5\t3905.25 # two\r\n"
      "-7350.0 3910.0\r\n"
      "-7340.0 3915.0\r\n"
      "-7330.0 3920.0\r\n"  // line 14: the fifth
      "-7320.0 3925.0\r\n"  // line 15: ignored
      "-7310.0 3930.0\r\n"
      "-7300.0 3935.0\r\n"  // line 17
      "<end:waypoints>\r\n"
      "trailing text outside the blocks is ignored\r\n";
  const Result<GotoList> list = ParseGotoList(text, "goto_l10.ma");
  ASSERT_TRUE(list.ok()) << list.status().ToString();
  ASSERT_EQ(list->waypoints.size(), 5U);
  EXPECT_NEAR(list->waypoints[1].lon_deg, -(74.0 + 0.5 / 60.0), 1e-12);
  EXPECT_NEAR(list->waypoints[1].lat_deg, 39.0 + 5.25 / 60.0, 1e-12);
  EXPECT_NEAR(list->waypoints[4].lon_deg, -(73.0 + 30.0 / 60.0), 1e-12);
  EXPECT_EQ(list->num_legs_to_run, -1);  // left out: the firmware's loop
  EXPECT_EQ(*list->capture_radius_m, 1000.0);
  ASSERT_EQ(list->warnings.size(), 1U);
  EXPECT_NE(list->warnings[0].find("goto_l10.ma:15: 8 waypoint lines"), std::string::npos)
      << list->warnings[0];
  EXPECT_NE(list->warnings[0].find("lines 15..17 are ignored"), std::string::npos)
      << list->warnings[0];
}

TEST(ExportSlocumGotoTest, NamesTheLineAndReasonOfMalformedFiles) {
  const std::string args = "<start:b_arg>\nb_arg: num_waypoints(nodim) 1\n<end:b_arg>\n";
  struct Case {
    std::string text;
    std::string message_start;
    std::string reason;
  };
  const std::vector<Case> cases = {
      {"# no header\n<start:b_arg>\n", "f.ma:2: ", "behavior_name=goto_list"},
      {"", "f.ma:1: ", "no behavior_name=goto_list"},
      {"behavior_name=yo\n", "f.ma:1: ", "behavior_name=goto_list"},
      {"behavior_name=goto_list\n" + args + "<start:waypoints>\n-7410.0 3900.0\n",
       "f.ma:5: ", "no <end:waypoints>"},
      {"behavior_name=goto_list\n" + args +
           "<start:waypoints>\n-7410.0 3900.0 12\n<end:waypoints>\n",
       "f.ma:6: ", "'longitude latitude'"},
      {"behavior_name=goto_list\n" + args + "<start:waypoints>\n-7460.0 3900.0\n<end:waypoints>\n",
       "f.ma:6: longitude -7460: ", "minutes must be below 60"},
      {"behavior_name=goto_list\n" + args + "<start:waypoints>\n-7410.0 9100.0\n<end:waypoints>\n",
       "f.ma:6: latitude 9100: ", "within +-90"},
      {"behavior_name=goto_list\n<start:b_arg>\nb_arg: num_waypoints(nodim) 1\n"
       "b_arg: num_waypoints(nodim) 2\n<end:b_arg>\n",
       "f.ma:4: ", "given twice"},
      {"behavior_name=goto_list\n<start:b_arg>\nb_arg: num_waypoints(nodim) two\n",
       "f.ma:3: ", "not a number"},
      {"behavior_name=goto_list\n<start:b_arg>\nb_arg: initial_wpt(enum) 1\n"
       "b_arg: num_waypoints(nodim) 1\n<end:b_arg>\n<start:waypoints>\n-7410.0 3900.0\n"
       "<end:waypoints>\n",
       "f.ma:3: ", "initial_wpt(enum) must be -2, -1 or 0..0"},
      {"behavior_name=goto_list\n<start:waypoints>\n-7410.0 3900.0\n<end:waypoints>\n",
       "f.ma:4: ", "no b_arg: num_waypoints(nodim)"},
      {"behavior_name=goto_list\n" + args, "f.ma:4: ", "no <start:waypoints>"},
  };
  for (const Case& c : cases) {
    const Result<GotoList> list = ParseGotoList(c.text, "f.ma");
    ASSERT_FALSE(list.ok()) << c.text;
    EXPECT_EQ(list.status().code(), StatusCode::kInvalidArgument);
    const std::string& message = list.status().message();
    EXPECT_EQ(message.rfind(c.message_start, 0), 0U) << message;
    EXPECT_NE(message.find(c.reason), std::string::npos) << message;
  }
}

TEST(ExportSlocumGotoTest, ReadGotoListReportsAMissingFileAsNotFound) {
  const Result<GotoList> list = ReadGotoList(SlocumFile("no_such_goto_l42.ma"));
  ASSERT_FALSE(list.ok());
  EXPECT_EQ(list.status().code(), StatusCode::kNotFound);
  EXPECT_NE(list.status().message().find("no_such_goto_l42.ma"), std::string::npos);
}

TEST(ExportSlocumGotoTest, WrittenListsReadBackToTheEncodingsPrecision) {
  for (const Plan& plan : {export_test::NewportPlan(7), export_test::EquatorPlan()}) {
    GotoListOptions options;
    options.list_number = 42;
    options.max_waypoints_per_file = 8;
    options.capture_radius_m = 250.0;
    const Result<std::vector<GotoFile>> files = WriteGotoLists(plan, options);
    ASSERT_TRUE(files.ok()) << files.status().ToString();
    ASSERT_EQ(files->size(), 1U);
    const GotoFile& file = files->front();
    EXPECT_EQ(file.file_name, "goto_l42.ma");
    const Result<GotoList> list = ParseGotoList(file.text, file.file_name);
    ASSERT_TRUE(list.ok()) << list.status().ToString() << "\n" << file.text;
    ASSERT_EQ(list->waypoints.size(), plan.waypoints.size() - 1);  // the start is left out
    for (std::size_t k = 0; k < list->waypoints.size(); ++k) {
      EXPECT_NEAR(list->waypoints[k].lon_deg, plan.waypoints[k + 1].lon_lat.lon_deg, kDdmmTolDeg);
      EXPECT_NEAR(list->waypoints[k].lat_deg, plan.waypoints[k + 1].lon_lat.lat_deg, kDdmmTolDeg);
    }
    EXPECT_EQ(static_cast<std::size_t>(list->num_waypoints), WaypointLines(file.text));
    EXPECT_EQ(list->num_legs_to_run, -2);
    EXPECT_EQ(list->initial_wpt, 0);
    EXPECT_EQ(list->capture_radius_m, 250.0);
    EXPECT_TRUE(list->warnings.empty());
    // The comments carry the departure, every ETA and the arrival.
    EXPECT_NE(file.text.find("Depart " + FormatRfc3339(plan.depart_time)), std::string::npos);
    for (std::size_t k = 1; k < plan.waypoints.size(); ++k) {
      EXPECT_NE(file.text.find("ETA " + FormatRfc3339(plan.waypoints[k].time)), std::string::npos)
          << k;
    }
    EXPECT_NE(file.text.find(FormatRfc3339(plan.arrival_time())), std::string::npos);
  }
}

TEST(ExportSlocumGotoTest, SplitsLongPlansIntoConsecutiveLists) {
  const Plan plan = export_test::NewportPlan(13);  // 12 waypoints after the start
  GotoListOptions options;
  options.list_number = 20;
  options.max_waypoints_per_file = 5;
  const Result<std::vector<GotoFile>> files = WriteGotoLists(plan, options);
  ASSERT_TRUE(files.ok()) << files.status().ToString();
  ASSERT_EQ(files->size(), 3U);
  const std::vector<std::string> names = {"goto_l20.ma", "goto_l21.ma", "goto_l22.ma"};
  const std::vector<std::size_t> sizes = {5, 5, 2};
  std::size_t next = 1;  // the plan waypoint the next file should start with
  for (std::size_t f = 0; f < files->size(); ++f) {
    const GotoFile& file = (*files)[f];
    EXPECT_EQ(file.file_name, names[f]);
    const Result<GotoList> list = ParseGotoList(file.text, file.file_name);
    ASSERT_TRUE(list.ok()) << list.status().ToString();
    ASSERT_EQ(list->waypoints.size(), sizes[f]);
    EXPECT_EQ(static_cast<std::size_t>(list->num_waypoints), WaypointLines(file.text));
    EXPECT_TRUE(list->warnings.empty());
    for (const LonLat& p : list->waypoints) {
      EXPECT_NEAR(p.lon_deg, plan.waypoints[next].lon_lat.lon_deg, kDdmmTolDeg) << next;
      EXPECT_NEAR(p.lat_deg, plan.waypoints[next].lon_lat.lat_deg, kDdmmTolDeg) << next;
      ++next;
    }
    if (f + 1 < files->size()) {
      EXPECT_NE(file.text.find("continues in " + names[f + 1]), std::string::npos);
    }
  }
  EXPECT_EQ(next, plan.waypoints.size());
}

TEST(ExportSlocumGotoTest, CommentsCannotBreakTheFile) {
  Plan plan = export_test::NewportPlan(3);
  plan.field = "evil\n<start:waypoints>\n-7410.0 3900.0";
  plan.warnings.emplace_back("two\r\nlines");
  const Result<std::vector<GotoFile>> files = WriteGotoLists(plan, GotoListOptions());
  ASSERT_TRUE(files.ok()) << files.status().ToString();
  const Result<GotoList> list = ParseGotoList(files->front().text, "goto_l10.ma");
  ASSERT_TRUE(list.ok()) << list.status().ToString();
  EXPECT_EQ(list->waypoints.size(), 2U);
  EXPECT_TRUE(list->warnings.empty());
}

TEST(ExportSlocumGotoTest, ValidatesOptionsNamingTheField) {
  const Plan plan = export_test::NewportPlan(13);
  struct Case {
    GotoListOptions options;
    std::string field;
  };
  std::vector<Case> cases(8);
  cases[0].options.list_number = 100;
  cases[0].field = "list_number: ";
  cases[1].options.list_number = -1;
  cases[1].field = "list_number: ";
  cases[2].options.max_waypoints_per_file = 0;
  cases[2].field = "max_waypoints_per_file: ";
  cases[3].options.capture_radius_m = 5.0;
  cases[3].field = "capture_radius_m: ";
  cases[4].options.capture_radius_m = std::nan("");
  cases[4].field = "capture_radius_m: ";
  cases[5].options.num_legs_to_run = 0;
  cases[5].field = "num_legs_to_run: ";
  cases[6].options.list_number = 98;  // 12 waypoints, 5 a file: 98, 99, 100
  cases[6].options.max_waypoints_per_file = 5;
  cases[6].field = "list_number: ";
  cases[7].options.num_legs_to_run = -1;  // a loop cannot span files
  cases[7].field = "num_legs_to_run: ";
  for (const Case& c : cases) {
    const Result<std::vector<GotoFile>> files = WriteGotoLists(plan, c.options);
    ASSERT_FALSE(files.ok()) << c.field;
    EXPECT_EQ(files.status().code(), StatusCode::kInvalidArgument);
    EXPECT_EQ(files.status().message().rfind(c.field, 0), 0U) << files.status().message();
  }
  GotoListOptions looping;
  looping.num_legs_to_run = -1;
  looping.max_waypoints_per_file = 12;
  EXPECT_TRUE(WriteGotoLists(plan, looping).ok());

  Plan start_only = plan;
  start_only.waypoints.resize(1);
  start_only.legs.clear();
  const Result<std::vector<GotoFile>> none = WriteGotoLists(start_only, GotoListOptions());
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.status().message().find("plan.waypoints: must have at least 2"), std::string::npos)
      << none.status().message();
}

// Found by fuzz/goto_list_fuzz.cc: a line's text went into the message raw (a tab, an escape
// sequence, a megabyte line). It is now escaped and cut, as core/common/safe_text.h does.
TEST(ExportSlocumGotoTest, ErrorsEchoTheFileEscapedAndBounded) {
  const std::string long_token(100000, '7');
  for (const std::string& text :
       {std::string("behavior_name=goto_list\n<start:b_arg>\nb_arg: x\x1b[31m\tred\n"),
        "behavior_name=goto_list\n<start:b_arg>\nb_arg: n(nodim) " + long_token + "x\n",
        "behavior_name=goto_list\n<start:b_arg>\nb_arg: num_waypoints(nodim) 1\n<end:b_arg>\n"
        "<start:waypoints>\n" +
            long_token + "\t1\n"}) {
    const Result<GotoList> list = ParseGotoList(text, "f.ma");
    ASSERT_FALSE(list.ok());
    const std::string& message = list.status().message();
    EXPECT_LT(message.size(), 1000U) << message.substr(0, 200);
    EXPECT_EQ(message.find_first_of("\t\n\x1b"), std::string::npos) << message;
    EXPECT_TRUE(message.starts_with("f.ma:3: ") || message.starts_with("f.ma:6: ")) << message;
  }
}

// A fuzz finding (fuzz/corpus/goto_list/escaped_name_and_value): a b_arg whose name and value are
// long runs of control bytes. Each echo is cut after kEchoBytes input bytes, but every escaped
// byte (\xNN) takes 4 characters: the message holds two such echoes and stays within that bound.
TEST(ExportSlocumGotoTest, AnErrorEchoesTwoEscapedTokensAtMost) {
  const std::string name = std::string(300, '\x01') + "(nodim)";
  const std::string value = "-" + std::string(300, '\x92');
  const Result<GotoList> list = ParseGotoList(
      "behavior_name=goto_list\n<start:b_arg>\nb_arg: " + name + " " + value + "\n", "f.ma");
  ASSERT_FALSE(list.ok());
  const std::string& message = list.status().message();
  EXPECT_TRUE(message.starts_with("f.ma:3: \\x01\\x01")) << message.substr(0, 200);
  EXPECT_NE(message.find("is not a number"), std::string::npos) << message.substr(0, 200);
  EXPECT_EQ(message.find('\x01'), std::string::npos);
  EXPECT_GT(message.size(), 4 * kEchoBytes) << "each echo quotes kEchoBytes bytes, escaped";
  EXPECT_LE(message.size(), 2 * (4 * kEchoBytes + 32) + 200) << message.size();
}

}  // namespace
}  // namespace zermelo::core
