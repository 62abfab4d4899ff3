// zermelo-read-bench: what reading a forecast through memory costs. For each real file of
// ../shared/data/ocean it times, alternating in one run, netCDF-C's own file access (ReadForecast,
// then ReadCurvilinearForecast when that answers FAILED_PRECONDITION: how LoadForecast read files
// before) and LoadForecast (the bytes read once, checked, parsed from memory by nc_open_mem; for
// netCDF-4 files HDF5's core driver). Prints best and median of --repeat loads each, their ratio,
// and the file's format. Not a test: a table for a person to read (release or ci build).
#include <algorithm>
#include <chrono>
#include <cstddef>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/forecast/curvilinear_reader.h"
#include "core/forecast/load_forecast.h"
#include "core/forecast/netcdf_reader.h"
#include "tests/bench/bench_main.h"
#include "tests/support/test_paths.h"

namespace zermelo::bench {
namespace {

// How LoadForecast read a file before it read the bytes into memory.
core::Status LoadThroughTheFile(const std::string& path) {
  core::Result<core::ForecastData> regular = core::ReadForecast(path);
  if (regular.ok()) return core::OkStatus();
  if (regular.status().code() != core::StatusCode::kFailedPrecondition) return regular.status();
  return core::ReadCurvilinearForecast(path).status();
}

core::Status LoadThroughMemory(const std::string& path) {
  return core::LoadForecast(path).status();
}

double Ms(Clock::duration d) {
  return std::chrono::duration<double, std::milli>(d).count();
}

// The first bytes say the format: "CDF\1" classic, "CDF\2" 64-bit offset, "\x89HDF" netCDF-4.
std::string Format(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string magic(4, '\0');
  in.read(magic.data(), 4);
  if (magic == std::string("CDF\x01", 4)) return "classic";
  if (magic == std::string("CDF\x02", 4)) return "64-bit offset";
  if (magic.substr(1, 3) == "HDF") return "netCDF-4";
  return "?";
}

}  // namespace

int BenchMain(int argc, char** argv) {
  CLI::App app{"Forecast load time through netCDF-C's file access and through memory"};
  std::string dir = test_paths::SharedDataDir() + "/ocean";
  int repeat = 7;
  app.add_option("--dir", dir, "folder of .nc files")->capture_default_str();
  app.add_option("--repeat", repeat, "loads of each kind per file (alternating)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  std::vector<std::filesystem::path> files;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    if (entry.path().extension() == ".nc") files.push_back(entry.path());
  }
  if (files.empty()) {
    std::cout << "SKIPPED: no .nc files in " << dir << "\n";
    return 0;
  }
  std::sort(files.begin(), files.end(), [](const auto& a, const auto& b) {
    return std::filesystem::file_size(a) > std::filesystem::file_size(b);
  });
  std::cout << std::left << std::setw(28) << "file" << std::setw(15) << "format" << std::right
            << std::setw(10) << "MB" << std::setw(12) << "file best" << std::setw(12) << "file med"
            << std::setw(12) << "mem best" << std::setw(12) << "mem med" << std::setw(12)
            << "mem/file"
            << "  (ms; best and median of " << repeat << ")\n";
  for (const auto& file : files) {
    const std::string path = file.string();
    std::vector<double> through_file;
    std::vector<double> through_memory;
    for (int r = 0; r < repeat; ++r) {
      // Alternating, so that the page cache and the machine's load treat both alike.
      for (int kind = 0; kind < 2; ++kind) {
        const auto start = Clock::now();
        const core::Status s = kind == 0 ? LoadThroughTheFile(path) : LoadThroughMemory(path);
        const double ms = Ms(Clock::now() - start);
        if (!s.ok()) {
          std::cerr << file.filename().string() << ": " << s.ToString() << "\n";
          return 1;
        }
        (kind == 0 ? through_file : through_memory).push_back(ms);
      }
    }
    const double file_best = *std::min_element(through_file.begin(), through_file.end());
    const double mem_best = *std::min_element(through_memory.begin(), through_memory.end());
    std::cout << std::left << std::setw(28) << file.filename().string() << std::setw(15)
              << Format(path) << std::right << std::fixed << std::setprecision(2) << std::setw(10)
              << static_cast<double>(std::filesystem::file_size(file)) / 1e6 << std::setw(12)
              << file_best << std::setw(12) << Median(through_file) << std::setw(12) << mem_best
              << std::setw(12) << Median(through_memory) << std::setw(12) << std::setprecision(3)
              << mem_best / file_best << "\n";
  }
  return 0;
}

}  // namespace zermelo::bench
