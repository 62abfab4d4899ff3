#include "core/common/usable_cpus.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <sched.h>

namespace zermelo::core {
namespace {

namespace fs = std::filesystem;

std::optional<std::string> ReadFirstLine(const fs::path& path) {
  std::ifstream file(path);
  std::string line;
  if (!file || !std::getline(file, line)) return std::nullopt;
  return line;
}

// cgroup v2 "cpu.max": "max 100000" (no limit) or "QUOTA PERIOD" in microseconds.
std::optional<double> ParseCpuMax(const std::string& line) {
  std::istringstream in(line);
  std::string quota;
  double period = 0.0;
  if (!(in >> quota >> period) || quota == "max" || period <= 0.0) return std::nullopt;
  try {
    const double value = std::stod(quota);
    if (value <= 0.0) return std::nullopt;
    return value / period;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

// The v2 path ("0::/kubepods/pod1/ctr") or the v1 cpu controller's path, from /proc/self/cgroup.
struct CgroupPaths {
  std::optional<std::string> unified;
  std::optional<std::string> cpu_v1;
};

CgroupPaths ReadCgroupPaths(const std::string& proc_self_cgroup) {
  CgroupPaths paths;
  std::ifstream file(proc_self_cgroup);
  std::string line;
  while (std::getline(file, line)) {
    const std::size_t first = line.find(':');
    const std::size_t second = line.find(':', first + 1);
    if (first == std::string::npos || second == std::string::npos) continue;
    const std::string controllers = line.substr(first + 1, second - first - 1);
    const std::string path = line.substr(second + 1);
    if (controllers.empty()) {
      paths.unified = path;
      continue;
    }
    std::istringstream list(controllers);
    std::string controller;
    while (std::getline(list, controller, ',')) {
      if (controller == "cpu") paths.cpu_v1 = path;
    }
  }
  return paths;
}

// The tightest cpu.max from the cgroup up to the root (a parent's limit binds its children).
std::optional<double> UnifiedQuota(const fs::path& root, const std::string& cgroup) {
  std::optional<double> tightest;
  fs::path relative = fs::path(cgroup).relative_path();
  while (true) {
    if (const auto line = ReadFirstLine(root / relative / "cpu.max")) {
      if (const auto quota = ParseCpuMax(*line)) {
        tightest = tightest ? std::min(*tightest, *quota) : *quota;
      }
    }
    if (relative.empty()) break;
    relative = relative.parent_path();
  }
  return tightest;
}

std::optional<double> V1Quota(const fs::path& root, const std::string& cgroup) {
  // Inside a container the v1 hierarchy is usually mounted at the container's own cgroup.
  for (const fs::path& dir : {root / "cpu" / fs::path(cgroup).relative_path(), root / "cpu"}) {
    const auto quota = ReadFirstLine(dir / "cpu.cfs_quota_us");
    const auto period = ReadFirstLine(dir / "cpu.cfs_period_us");
    if (!quota || !period) continue;
    try {
      const double q = std::stod(*quota);
      const double p = std::stod(*period);
      if (q > 0.0 && p > 0.0) return q / p;
      return std::nullopt;  // -1: no limit
    } catch (const std::exception&) {
      return std::nullopt;
    }
  }
  return std::nullopt;
}

int AffinityCpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof(set), &set) == 0) {
    const int count = CPU_COUNT(&set);
    if (count > 0) return count;
  }
  return static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
}

}  // namespace

std::optional<double> CgroupCpuQuota(const CpuLimitFiles& files) {
  const CgroupPaths paths = ReadCgroupPaths(files.proc_self_cgroup);
  if (paths.unified) {
    if (auto quota = UnifiedQuota(files.cgroup_root, *paths.unified)) return quota;
  }
  if (paths.cpu_v1) return V1Quota(files.cgroup_root, *paths.cpu_v1);
  return std::nullopt;
}

int UsableCpus(const CpuLimitFiles& files) {
  int cpus = AffinityCpus();
  if (const auto quota = CgroupCpuQuota(files)) {
    cpus = std::min(cpus, static_cast<int>(std::ceil(*quota - 1e-9)));
  }
  return std::max(1, cpus);
}

}  // namespace zermelo::core
