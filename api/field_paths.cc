#include "api/field_paths.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>

#include <google/protobuf/descriptor.h>

namespace zermelo::api {
namespace {

using google::protobuf::Descriptor;
using google::protobuf::FieldDescriptor;
using google::protobuf::Message;

// core's names (core/mission, core/field/navigable_water.cc, core/departure; the test scans them
// for every name they can emit) -> the mission request's fields.
constexpr std::array kCoreFieldPaths = {
    CoreFieldPath{"start", "mission.start"},
    CoreFieldPath{"goals", "mission.goals", "mission.goals_goto"},
    CoreFieldPath{"depart_time", "mission.depart"},
    CoreFieldPath{"speed", "mission.speed_mps"},
    CoreFieldPath{"grid_spacing", "mission.grid_spacing_m"},
    CoreFieldPath{"sectors", "mission.sectors"},
    CoreFieldPath{"tolerance", "mission.tolerance"},
    CoreFieldPath{"search", "mission.method"},
    CoreFieldPath{"refinement", "mission.refine_max_waypoints"},
    CoreFieldPath{"corridor_width", "mission.corridor_width_m"},
    CoreFieldPath{"dive", "mission.dive"},
    CoreFieldPath{"keep_out", "mission.keep_out"},
    CoreFieldPath{"min_depth_m", "mission.min_depth_m"},
    CoreFieldPath{"coast_margin_m", "mission.coast_margin_m"},
    CoreFieldPath{"bathymetry", "mission.bathymetry"},
    CoreFieldPath{"beyond_forecast", "mission.beyond_forecast"},
    CoreFieldPath{"eta_spread", "mission.eta_spread"},
    CoreFieldPath{"departure_window", "window"},
    CoreFieldPath{"departure_window.begin", "window.begin"},
    CoreFieldPath{"departure_window.end", "window.end"},
    CoreFieldPath{"departure_window.step", "window.step"},
    // core/departure's own options, filled from the window.
    CoreFieldPath{"window_begin", "window.begin"},
    CoreFieldPath{"window_end", "window.end"},
    CoreFieldPath{"step", "window.step"},
    CoreFieldPath{"time_tolerance", "window.tolerance"},
    // Set by the server, not by a request: its limits, its defaults and its plumbing.
    CoreFieldPath{"max_vertices", ""},
    CoreFieldPath{"corridor_coarse_spacing", ""},
    CoreFieldPath{"source", ""},
    CoreFieldPath{"routes", ""},
    CoreFieldPath{"labels", ""},
    CoreFieldPath{"max_refine_evaluations", ""},
    CoreFieldPath{"refine_candidates", ""},
    CoreFieldPath{"sample", ""},
    CoreFieldPath{"refine", ""},
    CoreFieldPath{"evaluator", ""},
};

bool IsNameChar(char c) {
  return std::islower(static_cast<unsigned char>(c)) != 0 ||
         std::isdigit(static_cast<unsigned char>(c)) != 0 || c == '_';
}

// The message's leading "name.name[3].name" before ": ", or "".
std::string_view LeadingName(std::string_view message) {
  const std::size_t colon = message.find(": ");
  if (colon == std::string_view::npos || colon == 0) return {};
  const std::string_view name = message.substr(0, colon);
  if (std::islower(static_cast<unsigned char>(name.front())) == 0) return {};
  const bool plain = std::all_of(name.begin(), name.end(), [](char c) {
    return IsNameChar(c) || c == '.' || c == '[' || c == ']';
  });
  return plain ? name : std::string_view();
}

bool HasMission(const Message& request) {
  const FieldDescriptor* mission = request.GetDescriptor()->FindFieldByName("mission");
  return mission != nullptr && mission->message_type() != nullptr && !mission->is_repeated();
}

// `name` is `key` or begins with it followed by a deeper segment or an index.
bool Extends(std::string_view name, std::string_view key) {
  if (!name.starts_with(key)) return false;
  return name.size() == key.size() || name[key.size()] == '.' || name[key.size()] == '[';
}

const CoreFieldPath* CoreEntry(std::string_view name) {
  const CoreFieldPath* best = nullptr;
  for (const CoreFieldPath& entry : kCoreFieldPaths) {
    if (Extends(name, entry.core) && (best == nullptr || entry.core.size() > best->core.size())) {
      best = &entry;
    }
  }
  return best;
}

std::optional<std::string> FromCoreName(std::string_view name, const Message& request) {
  const CoreFieldPath* entry = CoreEntry(name);
  if (entry == nullptr) return std::nullopt;
  if (entry->proto.empty()) return std::string();
  const std::string_view rest = name.substr(entry->core.size());
  const std::string path = std::string(entry->proto) + std::string(rest);
  std::string existing = ExistingFieldPath(path, request);
  if (existing.size() >= entry->proto.size()) return existing;
  if (rest.starts_with('[') && !entry->beyond.empty()) {
    return std::string(entry->beyond);  // an index past the request's own: a goto list's goal
  }
  return std::string();  // not a field of this request (a window in PlanMissionRequest)
}

}  // namespace

std::span<const CoreFieldPath> CoreFieldPaths() {
  return kCoreFieldPaths;
}

std::string ExistingFieldPath(std::string_view path, const Message& request) {
  const Message* message = &request;
  std::string existing;
  while (!path.empty() && message != nullptr) {
    const std::size_t dot = path.find('.');
    std::string_view segment = path.substr(0, dot);
    path = dot == std::string_view::npos ? std::string_view() : path.substr(dot + 1);
    std::optional<int> index;
    const std::size_t open = segment.find('[');
    if (open != std::string_view::npos) {
      const std::string_view digits = segment.substr(open + 1, segment.size() - open - 2);
      int k = 0;
      const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), k);
      if (!segment.ends_with(']') || error != std::errc() || end != digits.data() + digits.size()) {
        break;
      }
      index = k;
      segment = segment.substr(0, open);
    }
    const Descriptor* type = message->GetDescriptor();
    const FieldDescriptor* field = type->FindFieldByName(std::string(segment));
    if (field == nullptr || (index && !field->is_repeated()) || field->is_map()) break;
    const google::protobuf::Reflection* reflection = message->GetReflection();
    if (index && (*index < 0 || *index >= reflection->FieldSize(*message, field))) break;
    if (!existing.empty()) existing += '.';
    existing += segment;
    if (index) existing += "[" + std::to_string(*index) + "]";
    const Message* parent = message;
    message = nullptr;  // a scalar, or a repeated field without an index: the path ends here
    if (field->message_type() == nullptr) continue;
    if (index) {
      message = &reflection->GetRepeatedMessage(*parent, field, *index);
    } else if (!field->is_repeated()) {
      message = &reflection->GetMessage(*parent, field);
    }
  }
  return existing;
}

std::optional<std::string> RequestFieldPath(std::string_view message, const Message& request) {
  const std::string_view name = LeadingName(message);
  if (name.empty()) return std::nullopt;
  const bool mission = HasMission(request);
  if (mission) {
    if (std::optional<std::string> core = FromCoreName(name, request)) {
      if (core->empty()) return std::nullopt;
      return core;
    }
  }
  if (std::string direct = ExistingFieldPath(name, request); !direct.empty()) return direct;
  if (mission) {
    // The name's first segment at least must be a field of the mission.
    std::string below = ExistingFieldPath("mission." + std::string(name), request);
    if (below.starts_with("mission.")) return below;
  }
  return std::nullopt;
}

}  // namespace zermelo::api
