// What every benchmark program shares. bench_main.cc holds main(): it prints the build on
// stderr (a figure from an unoptimised build is no figure), runs the program's BenchMain and
// turns an exception into one line "<program>: <what>" on stderr and exit code 1. Each program
// defines BenchMain and keeps only its own cases and options.
#pragma once

#include <chrono>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace zermelo::bench {

// Defined by each benchmark program: parse `argv` (CLI11_PARSE) and run; the exit code.
int BenchMain(int argc, char** argv);

using Clock = std::chrono::steady_clock;

// Wall time since `start`, in seconds and in milliseconds.
double SecondsSince(Clock::time_point start);
double MsSince(Clock::time_point start);

// The median of `values` (the mean of the middle two for an even count); NaN when empty.
double Median(std::vector<double> values);

// --repeat: how many runs per timing (a positive number), `help` saying what is kept.
CLI::Option* AddRepeatOption(CLI::App& app, int& repeat, const std::string& help);
// --json: one JSON object on stdout instead of the text, `help` naming what it replaces.
CLI::Option* AddJsonFlag(CLI::App& app, bool& json, const std::string& help);

// "release build (NDEBUG), gcc 12.2.0, 2 usable CPUs": the build the figures come from.
std::string BuildDescription();

}  // namespace zermelo::bench
