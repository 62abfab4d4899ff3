// zermelo-bench: figures of the TVE search family on the meandering-jet benchmark of DESIGN.md.
//
// Not a test: it prints tables (or one JSON object with --json) for a person to read. Every mode
// goes through RunCase(), which runs one search `--repeat` times (keeping the best wall time) and
// re-flies the returned waypoints with the independent integrator of refly.h.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "core/field/analytic_fields.h"
#include "core/graph/grid_graph.h"
#include "core/search/search.h"
#include "tests/bench/bench_main.h"
#include "tests/bench/refly.h"
#include "tests/bench/text_table.h"
#include "tests/support/jet_cases.h"

namespace zermelo::bench {
namespace {

using core::SearchMethod;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kReferenceGrid = test_support::kJetGrid;
constexpr int kSectors = test_support::kJetSectors;
constexpr double kSpeed = test_support::kJetSpeed;

// A public case of DESIGN.md: T* from optimal control, and the exact optimum of the discrete
// problem on the reference graph (grid 0.4, 3 sectors).
using test_support::JetCase;
const std::array<JetCase, 3>& Cases() {
  return test_support::kJetCases;
}

constexpr std::array kAllMethods = {SearchMethod::kTve, SearchMethod::kItve,
                                    SearchMethod::kAStarTve, SearchMethod::kZTve,
                                    SearchMethod::kZAStarTve};

double DegToRad(double deg) {
  return deg * std::numbers::pi / 180.0;
}
double RadToDeg(double rad) {
  return rad * 180.0 / std::numbers::pi;
}
double Ratio(double a, double b) {
  return b != 0.0 ? a / b : kNaN;
}

// What to run.
struct RunConfig {
  const JetCase* jet_case = nullptr;
  double grid = kReferenceGrid;
  SearchMethod method = SearchMethod::kTve;
  double half_angle_rad = core::SearchOptions{}.zermelo_half_angle_rad;
  double relative_tolerance = core::EdgeCostOptions{}.relative_tolerance;
};

// What one run measured. Times are in the jet's dimensionless units, wall times in seconds.
struct Figures {
  std::int64_t edges = 0;
  bool reached = false;
  double travel_time = kNaN;
  double ratio_to_t_star = kNaN;
  std::optional<double> diff_to_graph_optimum;  // only on the reference graph
  double refly_rel_diff = kNaN;                 // re-flown arrival / reported arrival - 1
  std::uint64_t cfc = 0;
  std::uint64_t cmc = 0;
  std::uint64_t settled = 0;
  double wall_s = kNaN;  // best of the repeats
  bool fallback = false;

  double us_per_cfc() const { return 1e6 * Ratio(wall_s, static_cast<double>(cfc)); }
  double ns_per_cmc() const { return 1e9 * Ratio(wall_s, static_cast<double>(cmc)); }
  double cmc_per_cfc() const { return Ratio(static_cast<double>(cmc), static_cast<double>(cfc)); }
};

// One line of a table: a run and, where the mode compares with it, TVE on the same case.
struct Row {
  RunConfig config;
  Figures figures;
  std::optional<Figures> tve;
};

struct BenchContext {
  core::MeanderingJet jet;
  int repeat = 3;
  bool quick = false;
};

core::GridGraph MakeGraph(const core::CurrentField& field, double grid) {
  core::Result<core::GridGraph> graph = core::GridGraph::Create(field.Domain(), grid, kSectors);
  if (!graph.ok()) throw std::runtime_error(graph.status().ToString());
  return std::move(graph).value();
}

core::SearchProblem MakeProblem(const core::CurrentField& field, const core::GridGraph& graph,
                                const RunConfig& config) {
  core::SearchProblem problem;
  problem.graph = &graph;
  problem.field = &field;
  problem.start = config.jet_case->start;
  problem.goal = config.jet_case->goal;
  problem.depart_time = config.jet_case->depart_time;
  problem.cost.speed = kSpeed;
  problem.cost.relative_tolerance = config.relative_tolerance;
  return problem;
}

// The figures of one result; the caller fills in the wall time.
Figures Measure(const core::CurrentField& field, const RunConfig& config,
                const core::SearchResult& result) {
  const JetCase& jet_case = *config.jet_case;
  Figures figures;
  figures.cfc = result.stats.cost_function_calls;
  figures.cmc = result.stats.current_model_calls;
  figures.settled = result.stats.settled_vertices;
  figures.fallback = result.stats.zermelo_fallback;
  figures.reached = result.outcome == core::SearchOutcome::kReached;
  if (!figures.reached) return figures;
  figures.travel_time = result.travel_time;
  figures.ratio_to_t_star = result.travel_time / jet_case.t_star;
  if (config.grid == kReferenceGrid) {
    figures.diff_to_graph_optimum = result.travel_time - jet_case.graph_optimum;
  }
  const double refly_arrival = ReflyArrivalTime(field, result.path, kSpeed);
  figures.refly_rel_diff = (refly_arrival - jet_case.depart_time) / result.travel_time - 1.0;
  return figures;
}

// Runs one search `repeat` times: the counts come from the first run, the wall time is the best.
Figures RunCase(const BenchContext& context, const RunConfig& config) {
  const core::GridGraph graph = MakeGraph(context.jet, config.grid);
  const core::SearchProblem problem = MakeProblem(context.jet, graph, config);
  core::SearchOptions options;
  options.method = config.method;
  options.zermelo_half_angle_rad = config.half_angle_rad;

  std::optional<Figures> figures;
  double best_wall_s = std::numeric_limits<double>::infinity();
  for (int i = 0; i < context.repeat; ++i) {
    const core::Result<core::SearchResult> result = core::Search(problem, options);
    if (!result.ok()) throw std::runtime_error(result.status().ToString());
    best_wall_s = std::min(best_wall_s, result->stats.wall_s);
    if (!figures) figures = Measure(context.jet, config, *result);
  }
  figures->edges = graph.EdgeCount();
  figures->wall_s = best_wall_s;
  return *figures;
}

// ---- The four modes: each returns its rows; printing is shared. ----

std::vector<Row> MethodsRows(const BenchContext& context) {
  std::vector<Row> rows;
  for (const JetCase& jet_case : Cases()) {
    const RunConfig tve_config{.jet_case = &jet_case};
    const Figures tve = RunCase(context, tve_config);
    for (SearchMethod method : kAllMethods) {
      RunConfig config = tve_config;
      config.method = method;
      rows.push_back({config, method == SearchMethod::kTve ? tve : RunCase(context, config), tve});
    }
  }
  return rows;
}

std::vector<Row> ScalingRows(const BenchContext& context) {
  constexpr std::array kGrids = {0.4, 0.1, 0.05, 0.02};
  constexpr std::array kMethods = {SearchMethod::kTve, SearchMethod::kAStarTve,
                                   SearchMethod::kZAStarTve};
  std::vector<Row> rows;
  for (double grid : kGrids) {
    for (SearchMethod method : kMethods) {
      if (context.quick && method == SearchMethod::kTve && grid < 0.1) continue;
      const RunConfig config{.jet_case = Cases().data(), .grid = grid, .method = method};
      rows.push_back({config, RunCase(context, config), std::nullopt});
    }
  }
  return rows;
}

std::vector<Row> AngleRows(const BenchContext& context) {
  constexpr std::array kAnglesDeg = {15.0, 20.0, 25.0, 30.0, 35.0, 40.0, 45.0, 60.0};
  constexpr std::array kMethods = {SearchMethod::kZTve, SearchMethod::kZAStarTve};
  std::vector<Row> rows;
  for (const JetCase& jet_case : Cases()) {
    const Figures tve = RunCase(context, {.jet_case = &jet_case});
    for (SearchMethod method : kMethods) {
      for (double angle_deg : kAnglesDeg) {
        const RunConfig config{
            .jet_case = &jet_case, .method = method, .half_angle_rad = DegToRad(angle_deg)};
        rows.push_back({config, RunCase(context, config), tve});
      }
    }
  }
  return rows;
}

std::vector<Row> ToleranceRows(const BenchContext& context) {
  constexpr std::array kTolerances = {1e-4, 3e-5, 1e-5, 3e-6, 1e-6, 1e-7};
  std::vector<Row> rows;
  for (const JetCase& jet_case : Cases()) {
    for (double tolerance : kTolerances) {
      const RunConfig config{.jet_case = &jet_case,
                             .method = SearchMethod::kZAStarTve,
                             .relative_tolerance = tolerance};
      rows.push_back({config, RunCase(context, config), std::nullopt});
    }
  }
  return rows;
}

// ---- Text tables ----

std::string Count(std::uint64_t value) {
  return std::to_string(value);
}

double TravelTimeOf(const Figures& f) {
  return f.travel_time;
}
double CfcOf(const Figures& f) {
  return static_cast<double>(f.cfc);
}
double CmcOf(const Figures& f) {
  return static_cast<double>(f.cmc);
}
double WallOf(const Figures& f) {
  return f.wall_s;
}

// A ratio to the TVE run of the same case, or "-" when the row has none.
std::string TveRatio(const Row& row, double (*figure)(const Figures&), int digits) {
  if (!row.tve) return "-";
  return Fixed(Ratio(figure(row.figures), figure(*row.tve)), digits);
}

struct Column {
  std::string header;
  int width;
  std::function<std::string(const Row&)> cell;
};

// Every column any table shows, by key.
const std::map<std::string_view, Column>& Columns() {
  static const std::map<std::string_view, Column> kColumns = {
      {"case", {"case", 4, [](const Row& r) { return std::string(r.config.jet_case->name); }}},
      {"method",
       {"method", 6, [](const Row& r) { return std::string(SearchMethodName(r.config.method)); }}},
      {"grid", {"grid", 5, [](const Row& r) { return Fixed(r.config.grid, 2); }}},
      {"angle",
       {"angle", 5, [](const Row& r) { return Fixed(RadToDeg(r.config.half_angle_rad), 0); }}},
      {"tol", {"tol", 5, [](const Row& r) { return Sci(r.config.relative_tolerance, 0); }}},
      {"edges", {"edges", 8, [](const Row& r) { return std::to_string(r.figures.edges); }}},
      {"T", {"T", 9, [](const Row& r) { return Fixed(r.figures.travel_time, 6); }}},
      {"T/T*", {"T/T*", 7, [](const Row& r) { return Fixed(r.figures.ratio_to_t_star, 5); }}},
      {"T-Tg",
       {"T-Tgraph", 8,
        [](const Row& r) { return Sci(r.figures.diff_to_graph_optimum.value_or(kNaN), 1, true); }}},
      {"refly", {"refly", 8, [](const Row& r) { return Sci(r.figures.refly_rel_diff, 1, true); }}},
      {"CFC", {"CFC", 7, [](const Row& r) { return Count(r.figures.cfc); }}},
      {"CMC", {"CMC", 9, [](const Row& r) { return Count(r.figures.cmc); }}},
      {"settled", {"settled", 7, [](const Row& r) { return Count(r.figures.settled); }}},
      {"wall_ms", {"wall_ms", 7, [](const Row& r) { return Fixed(1e3 * r.figures.wall_s, 2); }}},
      {"wall_s", {"wall_s", 8, [](const Row& r) { return Fixed(r.figures.wall_s, 3); }}},
      {"us/CFC", {"us/CFC", 6, [](const Row& r) { return Fixed(r.figures.us_per_cfc(), 2); }}},
      {"ns/CMC", {"ns/CMC", 6, [](const Row& r) { return Fixed(r.figures.ns_per_cmc(), 1); }}},
      {"CMC/CFC", {"CMC/CFC", 7, [](const Row& r) { return Fixed(r.figures.cmc_per_cfc(), 2); }}},
      {"xT", {"T/Ttve", 8, [](const Row& r) { return TveRatio(r, TravelTimeOf, 5); }}},
      {"xCFC", {"xCFC", 5, [](const Row& r) { return TveRatio(r, CfcOf, 3); }}},
      {"xCMC", {"xCMC", 5, [](const Row& r) { return TveRatio(r, CmcOf, 3); }}},
      {"xwall", {"xwall", 5, [](const Row& r) { return TveRatio(r, WallOf, 3); }}},
      {"fb",
       {"fb", 3, [](const Row& r) { return std::string(r.figures.fallback ? "yes" : "no"); }}},
  };
  return kColumns;
}

void PrintTable(std::string_view title, const std::vector<std::string_view>& keys,
                const std::vector<Row>& rows) {
  std::vector<TextColumn> columns;
  columns.reserve(keys.size());
  for (std::string_view key : keys) {
    const Column& column = Columns().at(key);
    columns.push_back({column.header, column.width,
                       [&rows, &column](std::size_t r) { return column.cell(rows[r]); }});
  }
  PrintTextTable(title, columns, rows.size());
}

// ---- JSON: every figure of every row, whatever the table would show ----

nlohmann::json FiguresJson(const Figures& f) {
  nlohmann::json json = {
      {"edges", f.edges},
      {"reached", f.reached},
      {"travel_time", f.travel_time},
      {"ratio_to_t_star", f.ratio_to_t_star},
      {"refly_rel_diff", f.refly_rel_diff},
      {"cfc", f.cfc},
      {"cmc", f.cmc},
      {"settled_vertices", f.settled},
      {"wall_s", f.wall_s},
      {"us_per_cfc", f.us_per_cfc()},
      {"ns_per_cmc", f.ns_per_cmc()},
      {"cmc_per_cfc", f.cmc_per_cfc()},
      {"zermelo_fallback", f.fallback},
  };
  if (f.diff_to_graph_optimum) json["diff_to_graph_optimum"] = *f.diff_to_graph_optimum;
  return json;
}

nlohmann::json RowJson(const Row& row) {
  nlohmann::json json = FiguresJson(row.figures);
  json["case"] = row.config.jet_case->name;
  json["method"] = SearchMethodName(row.config.method);
  json["grid_spacing"] = row.config.grid;
  json["zermelo_half_angle_deg"] = RadToDeg(row.config.half_angle_rad);
  json["relative_tolerance"] = row.config.relative_tolerance;
  if (row.tve) {
    json["travel_time_ratio_tve"] = Ratio(TravelTimeOf(row.figures), TravelTimeOf(*row.tve));
    json["cfc_ratio_tve"] = Ratio(CfcOf(row.figures), CfcOf(*row.tve));
    json["cmc_ratio_tve"] = Ratio(CmcOf(row.figures), CmcOf(*row.tve));
    json["wall_ratio_tve"] = Ratio(WallOf(row.figures), WallOf(*row.tve));
  }
  return json;
}

// ---- Driving ----

struct Mode {
  std::string_view json_key;
  std::string title;
  std::vector<std::string_view> columns;
  std::function<std::vector<Row>(const BenchContext&)> rows;
};

std::vector<Mode> SelectedModes(bool methods, bool scaling, bool angle, bool tolerance,
                                int repeat) {
  const std::string best = ", best of " + std::to_string(repeat);
  std::vector<Mode> modes;
  if (methods) {
    modes.push_back({"methods",
                     "Methods: grid 0.4, 3 sectors, V 0.5" + best +
                         "; x* = ratio to tve; refly = re-flown T / T - 1",
                     {"case", "method", "T", "T/T*", "T-Tg", "CFC", "CMC", "settled", "wall_ms",
                      "xCFC", "xCMC", "xwall", "refly"},
                     MethodsRows});
  }
  if (scaling) {
    modes.push_back({"scaling",
                     "Scaling: P1, 3 sectors" + best,
                     {"grid", "method", "edges", "T", "T/T*", "CFC", "CMC", "settled", "wall_s",
                      "us/CFC", "ns/CMC", "refly"},
                     ScalingRows});
  }
  if (angle) {
    modes.push_back({"angle_sweep",
                     "Angle sweep: zermelo_half_angle in degrees, grid 0.4. x* = ratio to tve",
                     {"case", "method", "angle", "T", "xT", "xCFC", "xCMC", "xwall", "fb"},
                     AngleRows});
  }
  if (tolerance) {
    modes.push_back({"tolerance_sweep",
                     "Tolerance sweep: zatve, edge relative_tolerance, grid 0.4" + best,
                     {"case", "tol", "T", "T-Tg", "refly", "CFC", "CMC/CFC", "wall_ms", "us/CFC"},
                     ToleranceRows});
  }
  return modes;
}

}  // namespace

int BenchMain(int argc, char** argv) {
  CLI::App app{"Figures of the TVE search family on the meandering-jet benchmark (DESIGN.md)"};
  bool all = false;
  bool methods = false;
  bool scaling = false;
  bool angle = false;
  bool tolerance = false;
  bool json = false;
  BenchContext context;
  app.add_flag("--all", all, "Run all four modes");
  app.add_flag("--methods", methods, "Methods table on P1-P3 (default with --scaling)");
  app.add_flag("--scaling", scaling, "Grid scaling run on P1 (default with --methods)");
  app.add_flag("--sweep-angle", angle, "Sweep zermelo_half_angle for ztve and zatve");
  app.add_flag("--sweep-tolerance", tolerance, "Sweep the edge relative_tolerance for zatve");
  app.add_flag("--quick", context.quick, "Skip tve at the two finest grids of the scaling run");
  AddJsonFlag(app, json, "Print one JSON object instead of tables");
  AddRepeatOption(app, context.repeat, "Runs per timing; the best is kept");
  CLI11_PARSE(app, argc, argv);
  if (all) methods = scaling = angle = tolerance = true;
  if (!methods && !scaling && !angle && !tolerance) methods = scaling = true;

  nlohmann::json out = {{"repeat", context.repeat},
                        {"sectors", kSectors},
                        {"speed", kSpeed},
                        {"quick", context.quick}};
  for (const Mode& mode : SelectedModes(methods, scaling, angle, tolerance, context.repeat)) {
    const std::vector<Row> rows = mode.rows(context);
    if (json) {
      nlohmann::json& list = out[mode.json_key] = nlohmann::json::array();
      for (const Row& row : rows) list.push_back(RowJson(row));
    } else {
      PrintTable(mode.title, mode.columns, rows);
    }
  }
  if (json) std::cout << out.dump(2) << '\n';
  return 0;
}

}  // namespace zermelo::bench
