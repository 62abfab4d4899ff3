#include "plan/plan_options.h"

#include <array>
#include <cmath>
#include <utility>

#include "core/field/analytic_fields.h"
#include "plan/flag_parsing.h"

namespace zermelo::plan {
namespace {

using core::Result;
using core::Status;
using core::Vec2;

constexpr double kDefaultSpeed = 0.5;  // DESIGN.md's jet benchmark

using FieldPtr = std::unique_ptr<const core::CurrentField>;

std::string FormatPoint(const Vec2& p) {
  return "(" + FormatNumber(p.x()) + ", " + FormatNumber(p.y()) + ")";
}

std::string FormatBox(const core::Box& box) {
  return "[" + FormatNumber(box.min.x()) + ", " + FormatNumber(box.max.x()) + "] x [" +
         FormatNumber(box.min.y()) + ", " + FormatNumber(box.max.y()) + "]";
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

// Fills problem.cost.speed from --speed, then the flags both modes share.
Status SetCostAndSearch(const PlanFlags& flags, PlanSetup& setup) {
  setup.problem.cost.speed = kDefaultSpeed;
  if (flags.speed) {
    const Result<double> speed = ParsePositiveFlag("--speed", *flags.speed);
    if (!speed.ok()) return speed.status();
    setup.problem.cost.speed = *speed;
  }
  return ApplySearchFlags(flags.tolerance, flags.method, flags.timeout_s, setup.problem.cost,
                          setup.options, setup.timeout_s);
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
  if (Status s = SetCostAndSearch(flags, setup); !s.ok()) return s;
  setup.problem.field = setup.field.get();
  setup.problem.graph = setup.graph.get();
  return setup;
}

}  // namespace zermelo::plan
