// zermelo-forecast-bench: load time, memory and the cost of one current model call on the five
// real forecast files of ../shared/data/ocean (README.md there), for each interpolation scheme.
//
// Not a test: it prints tables (or one JSON object with --json) for a person to read. For each
// file it picks the reader (ReadForecast, and ReadCurvilinearForecast when that answers
// FAILED_PRECONDITION), times the load (best of --repeat), builds a GriddedCurrentField per scheme
// combination in a LocalFrame at the grid's centre, draws --calls random queries (water points
// inside Domain(), times in Span(), depths within the file's levels) before any timing, and times
// Velocity() and VelocityAndGradient() over them on one thread (best of --repeat), called through
// CurrentField& as the planner does. A checksum of the results keeps the calls alive. --sorted
// orders the queries in raster order to show how much of the cost is memory latency;
// --mission-km builds each field over a mission-sized area only, as the planner does (smaller
// lattice and velocity copy, so fewer cache misses). The harness alone (the loop with no field
// call) is timed too.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <ctime>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <sys/resource.h>

#include "core/common/status.h"
#include "core/field/axis_interpolation.h"
#include "core/field/current_field.h"
#include "core/field/gridded_field.h"
#include "core/forecast/curvilinear_forecast_data.h"
#include "core/forecast/curvilinear_reader.h"
#include "core/forecast/forecast_data.h"
#include "core/forecast/netcdf_reader.h"
#include "core/geo/local_frame.h"
#include "tests/bench/bench_main.h"
#include "tests/bench/text_table.h"
#include "tests/support/test_paths.h"

namespace zermelo::bench {
namespace {

using core::AxisScheme;
using core::InterpolationOptions;
using core::SpaceScheme;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kBytesPerMb = 1e6;
constexpr std::uint64_t kSeed = 20261214;
// Rejection sampling of water points gives up after this many tries per point (the French coast
// file is about 96 % fill).
constexpr int kMaxTriesPerPoint = 10000;
constexpr std::size_t kDefaultCalls = 1000000;
constexpr std::size_t kQuickCalls = 100000;
// --sorted orders the queries by bands of this height (m), then by x: neighbouring queries then
// touch neighbouring memory, as along a planner's edges, unlike random order.
constexpr double kSortBandM = 5000.0;

constexpr std::array<std::string_view, 5> kOceanFiles = {
    "wa_RTOFS_global.nc", "dataset_french_coast.nc", "WCOFS_subset.nc", "Nordic_subset.nc",
    "Arctic20_1to5Feb_2016.nc"};

// The scheme combinations timed, {space, depth, time}.
constexpr std::array<InterpolationOptions, 7> kCombos = {{
    {SpaceScheme::kBilinear, AxisScheme::kLinear, AxisScheme::kLinear},
    {SpaceScheme::kNearest, AxisScheme::kNearest, AxisScheme::kNearest},
    {SpaceScheme::kBilinear, AxisScheme::kCubic, AxisScheme::kCubic},
    {SpaceScheme::kBilinear, AxisScheme::kAkima, AxisScheme::kAkima},
    {SpaceScheme::kBicubic, AxisScheme::kLinear, AxisScheme::kLinear},
    {SpaceScheme::kBicubic, AxisScheme::kCubic, AxisScheme::kCubic},
    {SpaceScheme::kBicubic, AxisScheme::kAkima, AxisScheme::kAkima},
}};

// "bilinear/linear/linear".
std::string ComboName(const InterpolationOptions& o) {
  return std::string(core::SpaceSchemeName(o.space)) + "/" +
         std::string(core::AxisSchemeName(o.depth)) + "/" +
         std::string(core::AxisSchemeName(o.time));
}

// "bl-l-l": the column header of a combination.
std::string ComboShortName(const InterpolationOptions& o) {
  const auto space = [](SpaceScheme s) {
    switch (s) {
      case SpaceScheme::kNearest:
        return "n";
      case SpaceScheme::kBilinear:
        return "bl";
      case SpaceScheme::kBicubic:
        return "bc";
    }
    return "?";
  };
  const auto axis = [](AxisScheme s) { return core::AxisSchemeName(s).substr(0, 1); };
  return std::string(space(o.space)) + "-" + std::string(axis(o.depth)) + "-" +
         std::string(axis(o.time));
}

// A loaded file: exactly one of the two pointers is set.
struct Loaded {
  std::shared_ptr<const core::ForecastData> regular;
  std::shared_ptr<const core::CurvilinearForecastData> curvilinear;
};

core::Result<Loaded> Load(const std::string& path) {
  core::Result<core::ForecastData> regular = core::ReadForecast(path);
  if (regular.ok()) {
    return Loaded{.regular = std::make_shared<const core::ForecastData>(std::move(regular).value()),
                  .curvilinear = nullptr};
  }
  if (regular.status().code() != core::StatusCode::kFailedPrecondition) return regular.status();
  core::Result<core::CurvilinearForecastData> curvilinear = core::ReadCurvilinearForecast(path);
  if (!curvilinear.ok()) return curvilinear.status();
  return Loaded{.regular = nullptr,
                .curvilinear = std::make_shared<const core::CurvilinearForecastData>(
                    std::move(curvilinear).value())};
}

// One random query, drawn before any timing.
struct Query {
  core::Vec2 p;
  double depth_m = 0.0;
  double t = 0.0;
};

// What one scheme combination measured on one file.
struct SchemeFigures {
  InterpolationOptions requested;
  InterpolationOptions effective;
  std::size_t field_bytes = 0;
  double build_ms = kNaN;
  bool fell_back = false;         // a scheme differs on an axis that has more than one node
  double velocity_ns = kNaN;      // wall time per Velocity() call, best of the repeats
  double gradient_ns = kNaN;      // per VelocityAndGradient() call
  double velocity_cpu_ns = kNaN;  // the same in thread CPU time (not counting time descheduled)
  double gradient_cpu_ns = kNaN;
  double nan_fraction = kNaN;
  double checksum = 0.0;
};

// What one file measured; `error` set when it did not load (or a field did not build).
struct FileFigures {
  std::string name;
  std::string error;
  std::string kind;  // "regular" or "curvilinear"
  std::size_t n_x = 0;
  std::size_t n_y = 0;
  std::size_t n_depth = 0;
  std::size_t n_time = 0;
  double depth_min_m = kNaN;
  double depth_max_m = kNaN;
  double load_ms = kNaN;  // best of the repeats, reader choice included
  std::size_t data_bytes = 0;
  double draw_ms = kNaN;
  double water_acceptance = kNaN;  // water points / points tried
  // The harness alone: the same loop and checksum over the queries with no field call.
  double baseline_ns = kNaN;
  double baseline_checksum = 0.0;
  std::vector<SchemeFigures> schemes;
};

struct BenchConfig {
  std::string data_dir;
  std::size_t calls = kDefaultCalls;
  int repeat = 3;
  bool sorted = false;  // queries in raster order (bands of kSortBandM) instead of random order
  // > 0: each field covers only a mission area of this side (km) around the surface water node
  // nearest the grid's middle, as a planner builds it, and the queries lie in it; 0: the whole
  // file.
  double mission_km = 0.0;
};

core::LonLat GridCentre(const Loaded& loaded) {
  if (loaded.regular) {
    const core::ForecastData& d = *loaded.regular;
    return {0.5 * (d.lon_deg.front() + d.lon_deg.back()),
            0.5 * (d.lat_deg.front() + d.lat_deg.back())};
  }
  const core::CurvilinearForecastData& d = *loaded.curvilinear;
  const std::size_t cell = d.CellIndex(d.n_y / 2, d.n_x / 2);
  return {d.lon_deg[cell], d.lat_deg[cell]};
}

// The surface water node nearest (in index space) to the grid's middle node: a mission area
// centred on the grid's centre could lie on land (the French coast file's centre is inland).
template <typename Data, typename LonLatAt>
core::LonLat WaterNearMiddle(const Data& d, std::size_t n_x, std::size_t n_y, LonLatAt lon_lat) {
  std::size_t best_x = n_x / 2;
  std::size_t best_y = n_y / 2;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t y = 0; y < n_y; ++y) {
    for (std::size_t x = 0; x < n_x; ++x) {
      if (!d.IsWater(0, y, x)) continue;
      const double dx = static_cast<double>(x) - 0.5 * static_cast<double>(n_x);
      const double dy = static_cast<double>(y) - 0.5 * static_cast<double>(n_y);
      if (dx * dx + dy * dy < best) {
        best = dx * dx + dy * dy;
        best_x = x;
        best_y = y;
      }
    }
  }
  return lon_lat(best_x, best_y);
}

core::LonLat MissionCentre(const Loaded& loaded) {
  if (loaded.regular) {
    const core::ForecastData& d = *loaded.regular;
    return WaterNearMiddle(d, d.n_lon(), d.n_lat(), [&d](std::size_t x, std::size_t y) {
      return core::LonLat{d.lon_deg[x], d.lat_deg[y]};
    });
  }
  const core::CurvilinearForecastData& d = *loaded.curvilinear;
  return WaterNearMiddle(d, d.n_x, d.n_y, [&d](std::size_t x, std::size_t y) {
    return core::LonLat{d.lon_deg[d.CellIndex(y, x)], d.lat_deg[d.CellIndex(y, x)]};
  });
}

core::Result<core::GriddedCurrentField> MakeField(const Loaded& loaded,
                                                  const core::LocalFrame& frame,
                                                  const InterpolationOptions& options,
                                                  double mission_km) {
  std::optional<core::Box> area;
  if (mission_km > 0.0) {
    const double half_m = 500.0 * mission_km;
    area = core::Box{core::Vec2(-half_m, -half_m), core::Vec2(half_m, half_m)};
  }
  if (loaded.regular) {
    return core::GriddedCurrentField::Create(loaded.regular, frame, options, area);
  }
  return core::GriddedCurrentField::Create(loaded.curvilinear, frame, options, area);
}

// Uniform water points of the field's domain, uniform depths over its levels, uniform times over
// its span.
std::vector<Query> DrawQueries(const core::GriddedCurrentField& field, std::size_t count,
                               bool sorted, double& acceptance) {
  std::mt19937_64 rng(kSeed);
  const core::Box domain = field.Domain();
  const core::TimeWindow span = field.Span();
  std::uniform_real_distribution<double> x(domain.min.x(), domain.max.x());
  std::uniform_real_distribution<double> y(domain.min.y(), domain.max.y());
  std::uniform_real_distribution<double> depth(field.depths_m().front(), field.depths_m().back());
  std::uniform_real_distribution<double> time(span.begin, span.end);
  std::vector<Query> queries;
  queries.reserve(count);
  std::uint64_t tries = 0;
  // (point, depth) pairs are drawn together: a deep level may be water in few columns (or none,
  // like Nordic's 300 m level below its deepest rho point).
  const std::uint64_t max_tries = static_cast<std::uint64_t>(kMaxTriesPerPoint) * count;
  while (queries.size() < count) {
    if (++tries > max_tries) {
      throw std::runtime_error("fewer than " + std::to_string(count) + " water points in " +
                               std::to_string(max_tries) + " tries");
    }
    const double depth_m = field.depths_m().size() > 1 ? depth(rng) : field.depths_m().front();
    const core::Vec2 p(x(rng), y(rng));
    if (!field.IsWater(p, depth_m)) continue;
    queries.push_back({p, depth_m, time(rng)});
  }
  acceptance = static_cast<double>(count) / static_cast<double>(tries);
  if (sorted) {
    const auto band = [&domain](const Query& q) {
      return std::floor((q.p.y() - domain.min.y()) / kSortBandM);
    };
    std::sort(queries.begin(), queries.end(), [&band](const Query& a, const Query& b) {
      const double band_a = band(a);
      const double band_b = band(b);
      return band_a != band_b ? band_a < band_b : a.p.x() < b.p.x();
    });
  }
  return queries;
}

// Adds a finite value to the checksum and counts the others.
struct Checksum {
  double sum = 0.0;
  std::size_t non_finite = 0;

  void Add(double value) {
    const bool finite = std::isfinite(value);
    sum += finite ? value : 0.0;
    non_finite += finite ? 0 : 1;
  }
};

// This thread's CPU time in ns: unlike wall time, it leaves out the time the thread waited for a
// core (the benchmark machine is shared).
double ThreadCpuNs() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return 1e9 * static_cast<double>(now.tv_sec) + static_cast<double>(now.tv_nsec);
}

struct CallTime {
  double wall_ns = std::numeric_limits<double>::infinity();
  double cpu_ns = std::numeric_limits<double>::infinity();
};

// Best wall and CPU time per call over `repeat` passes of `call` over every query, in ns. The
// checksum and NaN count come from the last pass.
template <typename Call>
CallTime TimePerCall(const std::vector<Query>& queries, int repeat, Call call, Checksum& checksum) {
  CallTime best;
  const auto n = static_cast<double>(queries.size());
  for (int pass = 0; pass < repeat; ++pass) {
    Checksum local;
    const double cpu_start = ThreadCpuNs();
    const Clock::time_point start = Clock::now();
    for (const Query& q : queries) call(q, local);
    const double wall_ns = std::chrono::duration<double, std::nano>(Clock::now() - start).count();
    const double cpu_ns = ThreadCpuNs() - cpu_start;
    best.wall_ns = std::min(best.wall_ns, wall_ns / n);
    best.cpu_ns = std::min(best.cpu_ns, cpu_ns / n);
    checksum = local;
  }
  return best;
}

// Times one field; `field` is taken as the base class so each call is the virtual call the
// planner makes.
void TimeField(const core::CurrentField& field, const std::vector<Query>& queries, int repeat,
               SchemeFigures& figures) {
  Checksum velocity_sum;
  const CallTime velocity = TimePerCall(
      queries, repeat,
      [&field](const Query& q, Checksum& sum) {
        const core::Vec2 v = field.Velocity(q.p, q.depth_m, q.t);
        sum.Add(v.x() + v.y());
      },
      velocity_sum);
  Checksum gradient_sum;
  const CallTime gradient = TimePerCall(
      queries, repeat,
      [&field](const Query& q, Checksum& sum) {
        const core::CurrentSample s = field.VelocityAndGradient(q.p, q.depth_m, q.t);
        const core::VelocityGradient& g = s.gradient;
        sum.Add(s.velocity.x() + s.velocity.y() + g.u_x + g.u_y + g.v_x + g.v_y);
      },
      gradient_sum);
  figures.velocity_ns = velocity.wall_ns;
  figures.velocity_cpu_ns = velocity.cpu_ns;
  figures.gradient_ns = gradient.wall_ns;
  figures.gradient_cpu_ns = gradient.cpu_ns;
  figures.checksum = velocity_sum.sum + gradient_sum.sum;
  figures.nan_fraction =
      static_cast<double>(velocity_sum.non_finite) / static_cast<double>(queries.size());
}

FileFigures BenchFile(const BenchConfig& config, std::string_view name) {
  FileFigures figures;
  figures.name = name;
  const std::string path = (std::filesystem::path(config.data_dir) / name).string();

  std::optional<Loaded> loaded;
  for (int i = 0; i < config.repeat; ++i) {
    const Clock::time_point start = Clock::now();
    core::Result<Loaded> result = Load(path);
    const double ms = MsSince(start);
    if (!result.ok()) {
      figures.error = result.status().ToString();
      return figures;
    }
    figures.load_ms = i == 0 ? ms : std::min(figures.load_ms, ms);
    loaded = std::move(result).value();
  }
  if (loaded->regular) {
    const core::ForecastData& d = *loaded->regular;
    figures.kind = "regular";
    figures.n_x = d.n_lon();
    figures.n_y = d.n_lat();
    figures.n_depth = d.n_depth();
    figures.n_time = d.n_time();
    figures.depth_min_m = d.depth_m.front();
    figures.depth_max_m = d.depth_m.back();
    figures.data_bytes = d.BytesHeld();
  } else {
    const core::CurvilinearForecastData& d = *loaded->curvilinear;
    figures.kind = "curvilinear";
    figures.n_x = d.n_x;
    figures.n_y = d.n_y;
    figures.n_depth = d.n_depth();
    figures.n_time = d.n_time();
    figures.depth_min_m = d.depth_m.front();
    figures.depth_max_m = d.depth_m.back();
    figures.data_bytes = d.BytesHeld();
  }

  const core::LocalFrame frame(config.mission_km > 0.0 ? MissionCentre(*loaded)
                                                       : GridCentre(*loaded));
  std::vector<Query> queries;
  for (const InterpolationOptions& combo : kCombos) {
    SchemeFigures scheme;
    scheme.requested = combo;
    const Clock::time_point start = Clock::now();
    core::Result<core::GriddedCurrentField> field =
        MakeField(*loaded, frame, combo, config.mission_km);
    scheme.build_ms = MsSince(start);
    if (!field.ok()) {
      figures.error = ComboName(combo) + ": " + field.status().ToString();
      return figures;
    }
    scheme.effective = field->interpolation();
    scheme.fell_back = scheme.effective.space != combo.space ||
                       scheme.effective.time != combo.time ||
                       (figures.n_depth > 1 && scheme.effective.depth != combo.depth);
    scheme.field_bytes = field->BytesHeld();
    if (queries.empty()) {
      const Clock::time_point draw_start = Clock::now();
      queries = DrawQueries(*field, config.calls, config.sorted, figures.water_acceptance);
      figures.draw_ms = MsSince(draw_start);
      Checksum baseline_sum;
      figures.baseline_ns =
          TimePerCall(
              queries, config.repeat,
              [](const Query& q, Checksum& sum) { sum.Add(q.p.x() + q.p.y() + q.depth_m + q.t); },
              baseline_sum)
              .wall_ns;
      figures.baseline_checksum = baseline_sum.sum;
    }
    TimeField(*field, queries, config.repeat, scheme);
    figures.schemes.push_back(scheme);
  }
  return figures;
}

// ---- Text tables ----

std::string Mb(std::size_t bytes) {
  return Fixed(static_cast<double>(bytes) / kBytesPerMb, 3);
}

std::string GridShape(const FileFigures& f) {
  if (f.kind.empty()) return "-";
  return std::to_string(f.n_x) + "x" + std::to_string(f.n_y) + "x" + std::to_string(f.n_depth) +
         "x" + std::to_string(f.n_time);
}

// One line per file: its grid, load and memory, then ns per Velocity() call per combination
// ('*' where a short axis made the effective schemes differ from the requested ones).
void PrintSummary(const std::vector<FileFigures>& files, const BenchConfig& config) {
  std::vector<TextColumn> columns = {
      {"file", 24, [&](std::size_t r) { return files[r].name; }, true},
      {"grid", 11,
       [&](std::size_t r) { return files[r].kind.empty() ? std::string("FAILED") : files[r].kind; },
       true},
      {"nx*ny*nz*nt", 12, [&](std::size_t r) { return GridShape(files[r]); }},
      {"load_ms", 7, [&](std::size_t r) { return Fixed(files[r].load_ms, 2); }},
      {"data_MB", 7,
       [&](std::size_t r) {
         return files[r].kind.empty() ? std::string("-") : Mb(files[r].data_bytes);
       }},
  };
  for (std::size_t c = 0; c < kCombos.size(); ++c) {
    columns.push_back({ComboShortName(kCombos[c]), 7, [&files, c](std::size_t r) {
                         if (c >= files[r].schemes.size()) return std::string("-");
                         const SchemeFigures& s = files[r].schemes[c];
                         return Fixed(s.velocity_ns, 1) + (s.fell_back ? "*" : " ");
                       }});
  }
  PrintTextTable(
      "Velocity() ns per call, single thread, " + std::to_string(config.calls) +
          (config.sorted ? " sorted" : " random") + " water queries" +
          (config.mission_km > 0.0 ? " in a " + Fixed(config.mission_km, 0) + " km mission area"
                                   : std::string()) +
          ", best of " + std::to_string(config.repeat) +
          " (space-depth-time: n nearest, bl bilinear, bc bicubic, l linear, c cubic, "
          "a akima; * = a short axis made the effective schemes differ, see below)",
      columns, files.size());
}

// One line per file and combination.
void PrintDetail(const std::vector<FileFigures>& files) {
  struct Line {
    const FileFigures* file;
    const SchemeFigures* scheme;
  };
  std::vector<Line> lines;
  for (const FileFigures& f : files) {
    for (const SchemeFigures& s : f.schemes) lines.push_back({&f, &s});
  }
  const std::vector<TextColumn> columns = {
      {"file", 24, [&](std::size_t r) { return lines[r].file->name; }, true},
      {"requested", 24, [&](std::size_t r) { return ComboName(lines[r].scheme->requested); }, true},
      {"effective", 24, [&](std::size_t r) { return ComboName(lines[r].scheme->effective); }, true},
      {"build_ms", 8, [&](std::size_t r) { return Fixed(lines[r].scheme->build_ms, 2); }},
      {"field_MB", 8, [&](std::size_t r) { return Mb(lines[r].scheme->field_bytes); }},
      {"ns/vel", 7, [&](std::size_t r) { return Fixed(lines[r].scheme->velocity_ns, 1); }},
      {"cpu", 6, [&](std::size_t r) { return Fixed(lines[r].scheme->velocity_cpu_ns, 1); }},
      {"ns/v+grad", 9, [&](std::size_t r) { return Fixed(lines[r].scheme->gradient_ns, 1); }},
      {"cpu", 6, [&](std::size_t r) { return Fixed(lines[r].scheme->gradient_cpu_ns, 1); }},
      {"NaN%", 6, [&](std::size_t r) { return Fixed(100.0 * lines[r].scheme->nan_fraction, 2); }},
      {"checksum", 14, [&](std::size_t r) { return Fixed(lines[r].scheme->checksum, 3); }},
  };
  PrintTextTable(
      "Per scheme: field build time, field bytes (locator + slopes), ns per call (wall, and "
      "thread CPU time), share of NaN answers",
      columns, lines.size());
}

void PrintQueries(const std::vector<FileFigures>& files) {
  const std::vector<TextColumn> columns = {
      {"file", 24, [&](std::size_t r) { return files[r].name; }, true},
      {"depth_m", 14,
       [&](std::size_t r) {
         return Fixed(files[r].depth_min_m, 1) + ".." + Fixed(files[r].depth_max_m, 1);
       }},
      {"water%", 6, [&](std::size_t r) { return Fixed(100.0 * files[r].water_acceptance, 1); }},
      {"draw_ms", 8, [&](std::size_t r) { return Fixed(files[r].draw_ms, 1); }},
      {"harness_ns", 10, [&](std::size_t r) { return Fixed(files[r].baseline_ns, 2); }},
  };
  PrintTextTable(
      "Queries: depth range drawn from, share of domain points that were "
      "water, ns per query of the timing loop without any field call",
      columns, files.size());
}

// ---- JSON ----

nlohmann::json SchemesJson(const InterpolationOptions& o) {
  return {{"space", core::SpaceSchemeName(o.space)},
          {"depth", core::AxisSchemeName(o.depth)},
          {"time", core::AxisSchemeName(o.time)}};
}

nlohmann::json FileJson(const FileFigures& f) {
  nlohmann::json json = {{"file", f.name}};
  if (!f.error.empty()) json["error"] = f.error;
  if (f.kind.empty()) return json;
  json["grid"] = f.kind;
  json["n_x"] = f.n_x;
  json["n_y"] = f.n_y;
  json["n_depth"] = f.n_depth;
  json["n_time"] = f.n_time;
  json["depth_min_m"] = f.depth_min_m;
  json["depth_max_m"] = f.depth_max_m;
  json["load_ms"] = f.load_ms;
  json["data_bytes"] = f.data_bytes;
  json["draw_ms"] = f.draw_ms;
  json["water_acceptance"] = f.water_acceptance;
  json["harness_ns"] = f.baseline_ns;
  json["harness_checksum"] = f.baseline_checksum;
  nlohmann::json& schemes = json["schemes"] = nlohmann::json::array();
  for (const SchemeFigures& s : f.schemes) {
    schemes.push_back({{"requested", SchemesJson(s.requested)},
                       {"effective", SchemesJson(s.effective)},
                       {"field_bytes", s.field_bytes},
                       {"build_ms", s.build_ms},
                       {"velocity_ns", s.velocity_ns},
                       {"fell_back", s.fell_back},
                       {"velocity_and_gradient_ns", s.gradient_ns},
                       {"velocity_cpu_ns", s.velocity_cpu_ns},
                       {"velocity_and_gradient_cpu_ns", s.gradient_cpu_ns},
                       {"nan_fraction", s.nan_fraction},
                       {"checksum", s.checksum}});
  }
  return json;
}

// Peak resident set of the process so far, in bytes (Linux reports kilobytes).
std::size_t PeakRssBytes() {
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) != 0) return 0;
  return static_cast<std::size_t>(usage.ru_maxrss) * 1024;
}

// ---- Driving ----

}  // namespace

int BenchMain(int argc, char** argv) {
  CLI::App app{"Load time, memory and ns per current model call on the real forecast files"};
  BenchConfig config;
  config.data_dir = test_paths::SharedDataDir() + "/ocean";
  std::vector<std::string> names;
  bool quick = false;
  bool json = false;
  app.add_option("--data-dir", config.data_dir, "Folder of the forecast files")
      ->capture_default_str();
  app.add_option("--file", names, "File name(s) inside --data-dir (default: the five files)");
  CLI::Option* calls_option =
      app.add_option("--calls", config.calls, "Queries per timing (default 1e6, 1e5 with --quick)")
          ->check(CLI::PositiveNumber);
  app.add_flag("--quick", quick, "1e5 queries instead of 1e6 (unless --calls is given)");
  app.add_option("--repeat", config.repeat, "Loads and timing passes; the best is kept")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_flag("--sorted", config.sorted,
               "Queries in raster order (5 km bands) instead of random order: the memory-latency "
               "share of the cost");
  app.add_option("--mission-km", config.mission_km,
                 "Build each field over a square mission area of this side (km) around the water "
                 "node nearest the grid's middle, as a planner does, and query inside it "
                 "(default: the whole file)")
      ->check(CLI::NonNegativeNumber);
  AddJsonFlag(app, json, "Print one JSON object instead of tables");
  CLI11_PARSE(app, argc, argv);
  if (calls_option->count() == 0) config.calls = quick ? kQuickCalls : kDefaultCalls;
  if (names.empty()) names.assign(kOceanFiles.begin(), kOceanFiles.end());

  std::vector<FileFigures> files;
  files.reserve(names.size());
  bool failed = false;
  for (const std::string& name : names) {
    try {
      files.push_back(BenchFile(config, name));
    } catch (const std::exception& e) {
      FileFigures failed_file;
      failed_file.name = name;
      failed_file.error = e.what();
      files.push_back(std::move(failed_file));
    }
    if (!files.back().error.empty()) {
      failed = true;
      std::cerr << "zermelo-forecast-bench: " << name << ": " << files.back().error << '\n';
    }
  }

  const std::size_t peak_rss = PeakRssBytes();
  if (json) {
    nlohmann::json out = {{"data_dir", config.data_dir},
                          {"calls", config.calls},
                          {"repeat", config.repeat},
                          {"quick", quick},
                          {"query_order", config.sorted ? "sorted" : "random"},
                          {"mission_km", config.mission_km},
                          {"threads", 1},
                          {"peak_rss_bytes", peak_rss}};
    nlohmann::json& list = out["files"] = nlohmann::json::array();
    for (const FileFigures& f : files) list.push_back(FileJson(f));
    std::cout << out.dump(2) << '\n';
  } else {
    PrintSummary(files, config);
    PrintDetail(files);
    PrintQueries(files);
    std::cout << "\nLoad: wall ms, best of " << config.repeat
              << ", reader choice included (curvilinear files first go through ReadForecast's "
                 "rejection). data_MB: ForecastData::BytesHeld / 1e6. Peak RSS of the process: "
              << Mb(peak_rss) << " MB.\n";
    for (const FileFigures& f : files) {
      if (!f.error.empty()) std::cout << "FAILED " << f.name << ": " << f.error << '\n';
    }
  }
  return failed ? 1 : 0;
}

}  // namespace zermelo::bench
