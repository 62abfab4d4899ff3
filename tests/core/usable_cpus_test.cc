#include "core/common/usable_cpus.h"

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <gtest/gtest.h>
#include <sched.h>

namespace zermelo::core {
namespace {

namespace fs = std::filesystem;

class UsableCpusTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("zermelo_cpus_" + std::to_string(std::random_device{}()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(root_ / "sys");
    files_ = {(root_ / "proc_self_cgroup").string(), (root_ / "sys").string()};
  }
  void TearDown() override { fs::remove_all(root_); }
  void Write(const fs::path& relative, const std::string& text) {
    const fs::path path = root_ / relative;
    fs::create_directories(path.parent_path());
    std::ofstream(path) << text;
  }
  static int Affinity() {
    cpu_set_t set;
    CPU_ZERO(&set);
    EXPECT_EQ(sched_getaffinity(0, sizeof(set), &set), 0);
    return CPU_COUNT(&set);
  }

  fs::path root_;
  CpuLimitFiles files_;
};

TEST_F(UsableCpusTest, CgroupV2QuotaOfTheContainer) {
  Write("proc_self_cgroup", "0::/kubepods/burstable/pod7/ctr\n");
  Write("sys/kubepods/burstable/pod7/ctr/cpu.max", "150000 100000\n");
  Write("sys/cpu.max", "max 100000\n");
  ASSERT_TRUE(CgroupCpuQuota(files_).has_value());
  EXPECT_DOUBLE_EQ(*CgroupCpuQuota(files_), 1.5);
  EXPECT_EQ(UsableCpus(files_), std::min(Affinity(), 2));  // 1.5 CPUs: two threads, rounded up
}

TEST_F(UsableCpusTest, ATighterParentBindsTheChild) {
  Write("proc_self_cgroup", "0::/a/b\n");
  Write("sys/a/b/cpu.max", "400000 100000\n");
  Write("sys/a/cpu.max", "50000 100000\n");
  EXPECT_DOUBLE_EQ(*CgroupCpuQuota(files_), 0.5);
  EXPECT_EQ(UsableCpus(files_), 1);
}

TEST_F(UsableCpusTest, NoLimitMeansTheAffinityMask) {
  Write("proc_self_cgroup", "0::/user.slice\n");
  Write("sys/user.slice/cpu.max", "max 100000\n");
  EXPECT_FALSE(CgroupCpuQuota(files_).has_value());
  EXPECT_EQ(UsableCpus(files_), Affinity());
  fs::remove(root_ / "proc_self_cgroup");  // no cgroup file at all
  EXPECT_EQ(UsableCpus(files_), Affinity());
}

TEST_F(UsableCpusTest, CgroupV1CfsQuota) {
  Write("proc_self_cgroup", "12:memory:/docker/abc\n4:cpu,cpuacct:/docker/abc\n");
  Write("sys/cpu/docker/abc/cpu.cfs_quota_us", "300000\n");
  Write("sys/cpu/docker/abc/cpu.cfs_period_us", "100000\n");
  EXPECT_DOUBLE_EQ(*CgroupCpuQuota(files_), 3.0);
  Write("sys/cpu/docker/abc/cpu.cfs_quota_us", "-1\n");
  EXPECT_FALSE(CgroupCpuQuota(files_).has_value());
}

TEST_F(UsableCpusTest, GarbageIsNoLimit) {
  Write("proc_self_cgroup", "0::/x\n");
  for (const char* text : {"", "banana 100000", "100000 0", "-5 100000", "100000"}) {
    Write("sys/x/cpu.max", text);
    EXPECT_FALSE(CgroupCpuQuota(files_).has_value()) << "'" << text << "'";
    EXPECT_GE(UsableCpus(files_), 1);
  }
}

TEST(UsableCpusOnThisMachineTest, AtLeastOneAndNoMoreThanTheAffinityMask) {
  cpu_set_t set;
  CPU_ZERO(&set);
  ASSERT_EQ(sched_getaffinity(0, sizeof(set), &set), 0);
  const int cpus = UsableCpus();
  EXPECT_GE(cpus, 1);
  EXPECT_LE(cpus, CPU_COUNT(&set));
}

}  // namespace
}  // namespace zermelo::core
