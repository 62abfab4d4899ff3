// Batch planning (zermelo-plan --missions): the missions file's vocabulary, the shards, and the
// result files, checked against single zermelo-plan runs of the same missions.
#include "plan/plan_batch.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "plan/missions_file.h"
#include "plan/plan_command.h"

namespace zermelo::plan {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::vector<std::string> ArgsOf(const std::string& text, const std::string& id) {
  const core::Result<std::vector<PlannedMission>> missions = ParseMissionsFile(text, "/out");
  EXPECT_TRUE(missions.ok()) << missions.status().message();
  for (const PlannedMission& m : *missions) {
    if (m.id == id) return m.args;
  }
  ADD_FAILURE() << "no mission " << id;
  return {};
}

std::string ErrorOf(const std::string& text) {
  const core::Result<std::vector<PlannedMission>> missions = ParseMissionsFile(text, "/out");
  EXPECT_FALSE(missions.ok());
  return missions.ok() ? std::string() : missions.status().message();
}

TEST(MissionsFileTest, MissionKeysOverrideDefaultsAndSpellFlags) {
  const std::string text = R"({"defaults": {"forecast": "jet", "goal": "8.8,2", "quiet": true,
                                "sectors": 3},
                               "missions": [{"id": "a", "start": "0,0", "sectors": 2,
                                             "quiet": false, "goal": ["1,1", "2,-1.5"]}]})";
  EXPECT_EQ(ArgsOf(text, "a"),
            (std::vector<std::string>{"--forecast=jet", "--goal=1,1", "--goal=2,-1.5",
                                      "--sectors=2", "--start=0,0"}));
}

TEST(MissionsFileTest, RelativeOutputFilesGoUnderTheOutputDirectory) {
  const std::string text = R"({"missions": [{"id": "a", "geojson": "a.geojson",
                                             "kml": "/abs/a.kml", "forecast": "f.nc"}]})";
  EXPECT_EQ(ArgsOf(text, "a"), (std::vector<std::string>{"--geojson=/out/a.geojson",
                                                         "--kml=/abs/a.kml", "--forecast=f.nc"}));
}

TEST(MissionsFileTest, MalformedFilesNameTheMissionAndTheKey) {
  EXPECT_EQ(ErrorOf("{"), "missions file: not valid JSON");
  EXPECT_EQ(ErrorOf(R"({"missions": []})"), "missions: must be a non-empty array");
  EXPECT_NE(ErrorOf(R"({"mission": [{"id": "a"}]})").find("unknown key 'mission'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"missions": [{"start": "0,0"}]})").find("missions[0].id"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"missions": [{"id": "../etc/passwd"}]})").find("missions[0].id"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"missions": [{"id": "a"}, {"id": "a"}]})").find("used twice"),
            std::string::npos);
  EXPECT_EQ(ErrorOf(R"({"missions": [{"id": "a", "--start": "0,0"}]})"),
            "missions[a].--start: not a zermelo-plan flag's name");
  EXPECT_EQ(ErrorOf(R"({"missions": [{"id": "a", "json": true}]})"),
            "missions[a].json: batch planning sets this itself");
  EXPECT_EQ(ErrorOf(R"({"missions": [{"id": "a", "output": "table"}]})"),
            "missions[a].output: batch planning sets this itself");
  EXPECT_EQ(ErrorOf(R"({"missions": [{"id": "a", "start": {"x": 0}}]})"),
            "missions[a].start: must be a string or a number");
  EXPECT_EQ(ErrorOf(R"({"defaults": {"goal\n": "1,1"}, "missions": [{"id": "a"}]})"),
            "defaults.goal\\n: not a zermelo-plan flag's name");
}

TEST(MissionsFileTest, ShardsPartitionTheMissions) {
  std::mt19937 random(20261217);
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t missions = std::uniform_int_distribution<std::size_t>(0, 60)(random);
    const std::size_t count = std::uniform_int_distribution<std::size_t>(1, 12)(random);
    std::vector<int> owners(missions, 0);
    std::size_t largest = 0;
    std::size_t smallest = missions;
    for (std::size_t shard = 0; shard < count; ++shard) {
      const std::vector<std::size_t> mine = ShardMissions(missions, shard, count);
      EXPECT_TRUE(std::is_sorted(mine.begin(), mine.end()));
      for (const std::size_t i : mine) ++owners.at(i);
      largest = std::max(largest, mine.size());
      smallest = std::min(smallest, mine.size());
    }
    EXPECT_TRUE(std::all_of(owners.begin(), owners.end(), [](int n) { return n == 1; }))
        << missions << " missions, " << count << " shards";
    EXPECT_LE(largest - smallest, 1U);
  }
}

class PlanBatchTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("zermelo_batch_" + std::to_string(std::random_device{}()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    std::ofstream(dir_ / "missions.json") << R"({
      "defaults": {"forecast": "jet", "goal": "8.8,2", "grid-m": 0.4, "path": "graph"},
      "missions": [{"id": "centre", "start": "0,0"},
                   {"id": "north", "start": "0.5,1", "path": "smooth"},
                   {"id": "outside", "start": "-1,0"},
                   {"id": "south", "start": "0.5,-1", "method": "ztve"},
                   {"id": "late", "start": "0,0", "depart": 3}]})";
  }
  void TearDown() override { fs::remove_all(dir_); }

  int Run(std::size_t index, std::size_t count, bool resume = false) {
    BatchFlags flags{(dir_ / "missions.json").string(), (dir_ / "out").string(), index, count,
                     resume};
    std::ostringstream out;
    std::ostringstream err;
    const int code = RunBatch(flags, out, err);
    log_ += out.str() + err.str();
    return code;
  }
  json Result(const std::string& id) const {
    std::ifstream file(dir_ / "out" / (id + ".json"));
    return json::parse(file);
  }

  fs::path dir_;
  std::string log_;
};

TEST_F(PlanBatchTest, ShardsTogetherPlanEveryMissionAsASingleRunWould) {
  const int shard0 = Run(0, 2);
  const int shard1 = Run(1, 2);
  EXPECT_EQ(shard0, 2) << log_;  // "outside" (index 2) is shard 0's, and its start is bad
  EXPECT_EQ(shard1, 0) << log_;
  // Each mission's line names its outcome, read from the plan's JSON.
  EXPECT_NE(log_.find("centre: reached (exit 0)"), std::string::npos) << log_;
  EXPECT_NE(log_.find("outside: error: "), std::string::npos) << log_;
  std::set<std::string> written;
  for (const auto& entry : fs::directory_iterator(dir_ / "out")) {
    written.insert(entry.path().filename().string());
  }
  EXPECT_EQ(written, (std::set<std::string>{"centre.json", "late.json", "north.json",
                                            "outside.json", "south.json"}));
  const json outside = Result("outside");
  EXPECT_EQ(outside["exit_code"], 2);
  EXPECT_TRUE(outside["plan"].is_null());
  EXPECT_NE(outside["error"].get<std::string>().find("start: (-1, 0) is outside"),
            std::string::npos);

  const std::vector<std::string> common = {"--forecast", "jet",      "--goal",
                                           "8.8,2",      "--grid-m", "0.4"};
  const std::vector<std::pair<std::string, std::vector<std::string>>> singles = {
      {"centre", {"--start", "0,0", "--path", "graph"}},
      {"north", {"--start", "0.5,1", "--path", "smooth"}},
      {"south", {"--start", "0.5,-1", "--path", "graph", "--method", "ztve"}},
      {"late", {"--start", "0,0", "--path", "graph", "--depart", "3"}}};
  for (const auto& [id, own] : singles) {
    std::vector<std::string> args = common;
    args.insert(args.end(), own.begin(), own.end());
    args.emplace_back("--json");
    std::istringstream in;
    std::ostringstream out;
    std::ostringstream err;
    ASSERT_EQ(RunPlanCommand(args, in, out, err, false), 0) << id << ": " << err.str();
    const json single = json::parse(out.str())["result"]["plan"];
    const json batch = Result(id);
    EXPECT_EQ(batch["exit_code"], 0) << id;
    EXPECT_TRUE(batch["error"].is_null()) << id;
    EXPECT_EQ(batch["shard_count"], 2);
    const json& plan = batch["plan"]["result"]["plan"];
    EXPECT_EQ(plan["travel_time"], single["travel_time"]) << id;
    EXPECT_EQ(plan["waypoints"], single["waypoints"]) << id;
    // The same search (method, grid, path): the same vertices settled.
    EXPECT_EQ(plan["stats"]["settled_vertices"], single["stats"]["settled_vertices"]) << id;
    EXPECT_EQ(plan["stats"]["graph_waypoints"], single["stats"]["graph_waypoints"]) << id;
  }
  // The departure time matters in a time-varying field: "late" is not "centre" again.
  EXPECT_NE(Result("late")["plan"]["result"]["plan"]["travel_time"],
            Result("centre")["plan"]["result"]["plan"]["travel_time"]);
}

TEST_F(PlanBatchTest, ResumeKeepsTheResultsOfARestartedShard) {
  ASSERT_EQ(Run(1, 2), 0) << log_;
  std::ofstream(dir_ / "out" / "north.json") << R"({"kept": true})";
  fs::remove(dir_ / "out" / "south.json");  // shard 1 is missions 1 and 3: north and south
  ASSERT_EQ(Run(1, 2, /*resume=*/true), 0) << log_;
  EXPECT_TRUE(Result("north")["kept"].get<bool>());
  EXPECT_EQ(Result("south")["exit_code"], 0);
  ASSERT_EQ(Run(1, 2), 0) << log_;  // without --resume every mission is planned again
  EXPECT_FALSE(Result("north").contains("kept"));
}

TEST_F(PlanBatchTest, BadShardFlagsAndFilesAreRefusedBeforeAnyPlan) {
  EXPECT_EQ(Run(2, 2), 2);
  EXPECT_NE(log_.find("--shard-index: must be below --shard-count (2)"), std::string::npos);
  EXPECT_EQ(Run(0, 0), 2);
  EXPECT_NE(log_.find("--shard-count: must be 1 to"), std::string::npos);
  std::ofstream(dir_ / "missions.json") << R"({"missions": [{"id": "a"}, {"id": "a"}]})";
  EXPECT_EQ(Run(0, 1), 2);
  EXPECT_NE(log_.find("--missions: missions[1].id: 'a' is used twice"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / "out" / "a.json"));
}

}  // namespace
}  // namespace zermelo::plan
