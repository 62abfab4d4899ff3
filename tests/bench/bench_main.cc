#include "tests/bench/bench_main.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <filesystem>
#include <iostream>
#include <limits>

#include "core/common/usable_cpus.h"

namespace zermelo::bench {

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

double MsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

double Median(std::vector<double> values) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

CLI::Option* AddRepeatOption(CLI::App& app, int& repeat, const std::string& help) {
  return app.add_option("--repeat", repeat, help)->check(CLI::PositiveNumber);
}

CLI::Option* AddJsonFlag(CLI::App& app, bool& json, const std::string& help) {
  return app.add_flag("--json", json, help);
}

std::string BuildDescription() {
#ifdef NDEBUG
  std::string text = "optimised build (NDEBUG)";
#else
  std::string text = "build with assertions (no NDEBUG): figures are not representative";
#endif
#ifdef __VERSION__
  text += ", compiler " + std::string(__VERSION__);
#endif
  return text + ", " + std::to_string(core::UsableCpus()) + " usable CPUs";
}

}  // namespace zermelo::bench

int main(int argc, char** argv) {
  const std::string program =
      argc > 0 ? std::filesystem::path(argv[0]).filename().string() : "zermelo-bench";
  // stderr, so that --json output stays one JSON object on stdout.
  std::cerr << program << ": " << zermelo::bench::BuildDescription() << '\n';
  try {
    return zermelo::bench::BenchMain(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << program << ": " << e.what() << '\n';
    return 1;
  }
}
