#include "plan/plan_options.h"

#include <array>
#include <cmath>
#include <utility>

#include "core/common/status_macros.h"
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
  ASSIGN_OR_RETURN(const double grid, ParsePositiveFlag("--grid", flags.grid));
  ASSIGN_OR_RETURN(const int sectors, ParseSectorsFlag(flags.sectors));
  Result<core::GridGraph> graph = core::GridGraph::Create(domain, grid, sectors);
  if (!graph.ok()) return FlagError("--grid", graph.status().message());
  return std::make_unique<const core::GridGraph>(std::move(graph).value());
}

// Fills problem.start, goal and depart_time.
Status SetEndpoints(const PlanFlags& flags, const core::Box& domain, core::SearchProblem& problem) {
  ASSIGN_OR_RETURN(const Vec2 start, ParsePointFlag("--start", flags.start, domain));
  ASSIGN_OR_RETURN(const Vec2 goal, ParsePointFlag("--goal", flags.goal, domain));
  ASSIGN_OR_RETURN(const double t0, ParseNumberFlag("--t0", flags.t0));
  problem.start = start;
  problem.goal = goal;
  problem.depart_time = t0;
  return core::OkStatus();
}

// Fills problem.cost.speed from --speed, then the flags both modes share.
Status SetCostAndSearch(const PlanFlags& flags, PlanSetup& setup) {
  setup.problem.cost.speed = kDefaultSpeed;
  if (flags.speed) {
    ASSIGN_OR_RETURN(const double speed, ParsePositiveFlag("--speed", *flags.speed));
    setup.problem.cost.speed = speed;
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
  ASSIGN_OR_RETURN(FieldPtr field, MakeField(flags.field));
  setup.field = std::move(field);
  const core::Box domain = setup.field->Domain();
  RETURN_IF_ERROR(SetEndpoints(flags, domain, setup.problem));
  ASSIGN_OR_RETURN(std::unique_ptr<const core::GridGraph> graph, MakeGraph(flags, domain));
  setup.graph = std::move(graph);
  RETURN_IF_ERROR(CheckInGrid("--start", setup.problem.start, *setup.graph));
  RETURN_IF_ERROR(CheckInGrid("--goal", setup.problem.goal, *setup.graph));
  RETURN_IF_ERROR(SetCostAndSearch(flags, setup));
  setup.problem.field = setup.field.get();
  setup.problem.graph = setup.graph.get();
  return setup;
}

}  // namespace zermelo::plan
