#include "plan/plan_options.h"

#include <array>
#include <charconv>
#include <cmath>
#include <system_error>
#include <utility>

#include "core/field/analytic_fields.h"

namespace zermelo::plan {
namespace {

using core::InvalidArgument;
using core::Result;
using core::Status;
using core::Vec2;

constexpr double kDefaultSpeed = 0.5;          // DESIGN.md's jet benchmark
constexpr double kMaxTimeoutS = 1.0e7;         // keeps steady_clock arithmetic far from overflow
constexpr double kMaxRelativeTolerance = 0.1;  // EdgeCostOptions::Validate's upper bound
constexpr std::size_t kMaxQuotedChars = 40;

using FieldPtr = std::unique_ptr<const core::CurrentField>;

// The user's text in quotes, cut short and with control characters replaced, so that an error
// stays one line.
std::string Quote(std::string_view text) {
  std::string quoted = "'";
  for (std::size_t i = 0; i < text.size() && i < kMaxQuotedChars; ++i) {
    const char c = text[i];
    quoted += (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) ? '?' : c;
  }
  if (text.size() > kMaxQuotedChars) quoted += "...";
  return quoted + "'";
}

Status FlagError(std::string_view flag, const std::string& reason) {
  return InvalidArgument(std::string(flag) + ": " + reason);
}

std::string FormatPoint(const Vec2& p) {
  return "(" + FormatNumber(p.x()) + ", " + FormatNumber(p.y()) + ")";
}

std::string FormatBox(const core::Box& box) {
  return "[" + FormatNumber(box.min.x()) + ", " + FormatNumber(box.max.x()) + "] x [" +
         FormatNumber(box.min.y()) + ", " + FormatNumber(box.max.y()) + "]";
}

Result<double> ParseNumberFlag(std::string_view flag, std::string_view text) {
  const std::optional<double> value = ParseFiniteNumber(text);
  if (!value) return FlagError(flag, "expected a finite number (got " + Quote(text) + ")");
  return *value;
}

Result<double> ParsePositiveFlag(std::string_view flag, std::string_view text) {
  Result<double> value = ParseNumberFlag(flag, text);
  if (value.ok() && !(*value > 0.0)) {
    return FlagError(flag, "must be positive (got " + FormatNumber(*value) + ")");
  }
  return value;
}

Result<Vec2> ParsePointFlag(std::string_view flag, std::string_view text, const core::Box& domain) {
  const std::optional<Vec2> point = ParsePoint(text);
  if (!point) {
    return FlagError(flag, "expected X,Y with two finite numbers (got " + Quote(text) + ")");
  }
  if (!domain.Contains(*point)) {
    return FlagError(flag,
                     FormatPoint(*point) + " is outside the field's domain " + FormatBox(domain));
  }
  return *point;
}

Result<int> ParseSectorsFlag(std::string_view text) {
  const std::optional<int> sectors = ParseInt(text);
  if (!sectors || *sectors < 1 || *sectors > 8) {
    return FlagError("--sectors", "expected an integer in 1..8 (got " + Quote(text) + ")");
  }
  return *sectors;
}

Result<core::SearchMethod> ParseMethodFlag(std::string_view text) {
  const std::optional<core::SearchMethod> method = core::ParseSearchMethod(text);
  if (!method) {
    return FlagError(
        "--method", "unknown method " + Quote(text) + " (expected tve, itve, atve, ztve or zatve)");
  }
  return *method;
}

Result<double> ParseToleranceFlag(std::string_view text) {
  Result<double> tolerance = ParseNumberFlag("--tolerance", text);
  if (tolerance.ok() && !(*tolerance > 0.0 && *tolerance < kMaxRelativeTolerance)) {
    return FlagError("--tolerance", "must be in (0, 0.1) (got " + FormatNumber(*tolerance) + ")");
  }
  return tolerance;
}

Result<double> ParseTimeoutFlag(std::string_view text) {
  Result<double> timeout = ParsePositiveFlag("--timeout-s", text);
  if (timeout.ok() && *timeout > kMaxTimeoutS) {
    return FlagError("--timeout-s", "must be at most 1e7 s (got " + FormatNumber(*timeout) + ")");
  }
  return timeout;
}

Status CheckInGrid(std::string_view flag, const Vec2& p, const core::GridGraph& graph) {
  const core::Box box = graph.Bounds();
  if (box.Contains(p)) return core::OkStatus();
  return FlagError(flag, FormatPoint(p) + " is outside the grid's vertices " + FormatBox(box) +
                             " (--grid " + FormatNumber(graph.spacing()) +
                             " does not divide the domain)");
}

Result<std::unique_ptr<const core::GridGraph>> MakeGraph(const PlanFlags& flags,
                                                         const core::Box& domain) {
  const Result<double> grid = ParsePositiveFlag("--grid", flags.grid);
  if (!grid.ok()) return grid.status();
  const Result<int> sectors = ParseSectorsFlag(flags.sectors);
  if (!sectors.ok()) return sectors.status();
  Result<core::GridGraph> graph = core::GridGraph::Create(domain, *grid, *sectors);
  if (!graph.ok()) return FlagError("--grid", graph.status().message());
  return std::make_unique<const core::GridGraph>(std::move(graph).value());
}

// Fills problem.start, goal and depart_time.
Status SetEndpoints(const PlanFlags& flags, const core::Box& domain, core::SearchProblem& problem) {
  const Result<Vec2> start = ParsePointFlag("--start", flags.start, domain);
  if (!start.ok()) return start.status();
  const Result<Vec2> goal = ParsePointFlag("--goal", flags.goal, domain);
  if (!goal.ok()) return goal.status();
  const Result<double> t0 = ParseNumberFlag("--t0", flags.t0);
  if (!t0.ok()) return t0.status();
  problem.start = *start;
  problem.goal = *goal;
  problem.depart_time = *t0;
  return core::OkStatus();
}

// Fills problem.cost from --speed and --tolerance.
Status SetCost(const PlanFlags& flags, core::SearchProblem& problem) {
  problem.cost.speed = kDefaultSpeed;
  if (flags.speed) {
    const Result<double> speed = ParsePositiveFlag("--speed", *flags.speed);
    if (!speed.ok()) return speed.status();
    problem.cost.speed = *speed;
  }
  if (flags.tolerance) {
    const Result<double> tolerance = ParseToleranceFlag(*flags.tolerance);
    if (!tolerance.ok()) return tolerance.status();
    problem.cost.relative_tolerance = *tolerance;
  }
  return core::OkStatus();
}

// Fills options.method and the timeout.
Status SetSearchOptions(const PlanFlags& flags, PlanSetup& setup) {
  const Result<core::SearchMethod> method = ParseMethodFlag(flags.method);
  if (!method.ok()) return method.status();
  setup.options.method = *method;
  if (flags.timeout_s) {
    const Result<double> timeout = ParseTimeoutFlag(*flags.timeout_s);
    if (!timeout.ok()) return timeout.status();
    setup.timeout_s = *timeout;
  }
  return core::OkStatus();
}

Result<FieldPtr> MakeFieldWithPair(std::string_view kind, std::string_view pair) {
  const std::optional<Vec2> values = ParsePoint(pair);
  const std::string names = kind == "uniform" ? "U,V" : "U0,S";
  if (!values) {
    return FlagError("--field", std::string(kind) + " needs " + names +
                                    " with two finite numbers (got " + Quote(pair) + ")");
  }
  const core::Box domain = core::MeanderingJet::kDomain;
  if (kind == "uniform") return FieldPtr(std::make_unique<core::UniformCurrent>(*values, domain));
  return FieldPtr(std::make_unique<core::LinearShear>(values->x(), values->y(), domain));
}

}  // namespace

std::optional<double> ParseFiniteNumber(std::string_view text) {
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::optional<int> ParseInt(std::string_view text) {
  int value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end) return std::nullopt;
  return value;
}

std::optional<Vec2> ParsePoint(std::string_view text) {
  const std::size_t comma = text.find(',');
  if (comma == std::string_view::npos) return std::nullopt;
  const std::optional<double> x = ParseFiniteNumber(text.substr(0, comma));
  const std::optional<double> y = ParseFiniteNumber(text.substr(comma + 1));
  if (!x || !y) return std::nullopt;
  return Vec2(*x, *y);
}

Result<FieldPtr> MakeField(std::string_view spec) {
  if (spec == "jet") return FieldPtr(std::make_unique<core::MeanderingJet>());
  const std::size_t colon = spec.find(':');
  const std::string_view kind = spec.substr(0, colon);
  if ((kind == "uniform" || kind == "shear") && colon != std::string_view::npos) {
    return MakeFieldWithPair(kind, spec.substr(colon + 1));
  }
  return FlagError("--field",
                   "unknown field " + Quote(spec) + " (expected jet, uniform:U,V or shear:U0,S)");
}

Result<PlanSetup> BuildPlanSetup(const PlanFlags& flags) {
  PlanSetup setup;
  setup.field_spec = flags.field;
  Result<FieldPtr> field = MakeField(flags.field);
  if (!field.ok()) return field.status();
  setup.field = std::move(field).value();
  const core::Box domain = setup.field->Domain();
  if (Status s = SetEndpoints(flags, domain, setup.problem); !s.ok()) return s;
  Result<std::unique_ptr<const core::GridGraph>> graph = MakeGraph(flags, domain);
  if (!graph.ok()) return graph.status();
  setup.graph = std::move(graph).value();
  if (Status s = CheckInGrid("--start", setup.problem.start, *setup.graph); !s.ok()) return s;
  if (Status s = CheckInGrid("--goal", setup.problem.goal, *setup.graph); !s.ok()) return s;
  if (Status s = SetCost(flags, setup.problem); !s.ok()) return s;
  if (Status s = SetSearchOptions(flags, setup); !s.ok()) return s;
  setup.problem.field = setup.field.get();
  setup.problem.graph = setup.graph.get();
  return setup;
}

}  // namespace zermelo::plan
