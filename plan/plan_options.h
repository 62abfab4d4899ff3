// zermelo-plan's command line, turned into a validated core search.
//
// PlanFlags holds the flags as the user typed them (text), so that every value goes through the
// strict parsers below and every rejection names its flag. BuildPlanSetup() owns the field and
// the graph the SearchProblem points into. Errors are INVALID_ARGUMENT whose message starts with
// the flag, e.g. "--start: (-1, 0) is outside the field's domain [0, 10] x [-4, 4]".
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "core/common/format.h"
#include "core/common/status.h"
#include "core/common/vec2.h"
#include "core/field/current_field.h"
#include "core/graph/grid_graph.h"
#include "core/search/search.h"
#include "plan/flag_parsing.h"

namespace zermelo::plan {

// The flags as typed; empty optionals were not given.
struct PlanFlags {
  std::string field = "jet";
  std::string start;
  std::string goal;
  std::string t0 = "0";
  std::string grid = "0.4";
  std::string sectors = "3";
  std::string method = "zatve";
  std::optional<std::string> speed;
  std::optional<std::string> tolerance;
  std::optional<std::string> timeout_s;
};

// The current selected by --field: "jet" (MeanderingJet), "uniform:U,V" or "shear:U0,S"
// (UniformCurrent, LinearShear over the jet's domain). The one place a new field source goes.
core::Result<std::unique_ptr<const core::CurrentField>> MakeField(std::string_view spec);

// Everything one run needs. Movable: the field and graph live on the heap, so the pointers in
// `problem` stay valid.
struct PlanSetup {
  std::string field_spec;
  std::shared_ptr<const core::CurrentField> field;
  std::unique_ptr<const core::GridGraph> graph;
  core::SearchProblem problem;
  core::SearchOptions options;
  std::optional<double> timeout_s;  // wall-clock budget of the search
};

// Parses and validates every flag (the first bad one wins) and builds the field and the grid
// GridGraph::Create(field.Domain(), grid, sectors).
core::Result<PlanSetup> BuildPlanSetup(const PlanFlags& flags);

}  // namespace zermelo::plan
