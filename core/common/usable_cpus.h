// How many CPUs this process may really use: the smallest of the CPUs in its affinity mask and
// its cgroup's CPU quota (cgroup v2 cpu.max on every level up to the root, or cgroup v1
// cpu.cfs_quota_us / cpu.cfs_period_us), rounded up. In a container limited to 2 CPUs on a
// 64-core node, std::thread::hardware_concurrency() says 64; a pool of 64 planning threads
// would then be throttled by the CFS quota and every plan would run slower.
#pragma once

#include <optional>
#include <string>

namespace zermelo::core {

// Where the kernel's files are; tests point these at a directory of their own.
struct CpuLimitFiles {
  std::string proc_self_cgroup = "/proc/self/cgroup";
  std::string cgroup_root = "/sys/fs/cgroup";
};

// The CPU quota of the cgroup that `files.proc_self_cgroup` names, as a number of CPUs
// (quota / period, not rounded), or nothing when no level sets one ("max", no file).
std::optional<double> CgroupCpuQuota(const CpuLimitFiles& files = {});

// max(1, min(affinity CPUs (else hardware_concurrency), ceil(cgroup quota))).
int UsableCpus(const CpuLimitFiles& files = {});

}  // namespace zermelo::core
