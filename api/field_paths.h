// Which request field an error is about, as a proto field path ("mission.start.geo.lon_deg",
// "window.step", "points[2].geo.lat_deg"): what a google.rpc.BadRequest.FieldViolation names.
//
// Every INVALID_ARGUMENT and OUT_OF_RANGE message that a field caused begins with the field's name
// and ": " (STYLE.md). The conversions in this folder name proto fields below the mission
// ("start.geo.lon_deg") or the request ("window.step"); core names its own fields ("speed",
// "departure_window.step"), which CoreFieldPaths() maps to proto paths in one table. A path is only
// given when it exists in the request: every segment a field of its message, every index within
// its repeated field. gRPC-free: the server and its tests share it.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include <google/protobuf/message.h>

namespace zermelo::api {

// A name core's validation puts before ": " in a mission's error, and the field of a mission
// request (PlanMissionRequest, OptimizeDepartureRequest, CompareForecastsRequest: each has
// `mission`; the window is OptimizeDepartureRequest's) that it stands for. An empty `proto` is a
// core field no request sets (the server's own limits and plumbing): no violation names it.
struct CoreFieldPath {
  std::string_view core;
  std::string_view proto;
  // Where an index beyond the proto's repeated field points instead: core numbers the goals of
  // `goals` and then those read from `goals_goto`.
  std::string_view beyond = {};
};
std::span<const CoreFieldPath> CoreFieldPaths();

// The field that `message` names, as a path in `request`; nullopt when the message does not begin
// with a field name that exists there. In a request that has a `mission` field, core's names are
// mapped first, then a name is looked up in the request, then below its mission. A name deeper
// than the request's fields ("dive.some_core_name") gives the deepest field that exists.
std::optional<std::string> RequestFieldPath(std::string_view message,
                                            const google::protobuf::Message& request);

// The longest leading part of `path` that exists in `request` ("" when not even its first
// segment does).
std::string ExistingFieldPath(std::string_view path, const google::protobuf::Message& request);

}  // namespace zermelo::api
