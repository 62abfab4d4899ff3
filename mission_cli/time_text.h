// Times and lengths of time as a pilot types and reads them: RFC 3339 UTC times
// ("2024-10-29T00:00:00Z"), durations ("1h", "30min", "90s", "1h30min", "2d", or a plain number of
// seconds) and travel times ("3 d 11 h 24 min"). Pure functions, thread-safe.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include <google/protobuf/duration.pb.h>
#include <google/protobuf/timestamp.pb.h>

namespace zermelo::mission_cli {

// A whole, finite decimal number ("0.3", "-124.5", "1e3"); nullopt for anything else (NaN, inf,
// trailing text, empty). Leading and trailing spaces are ignored.
std::optional<double> ParseNumber(std::string_view text);

// An RFC 3339 time with a zone ("Z" or "+02:00"); nullopt if it does not parse.
std::optional<google::protobuf::Timestamp> ParseRfc3339(std::string_view text);

// "2024-10-31T11:23:45Z": UTC, rounded to the nearest second.
std::string FormatRfc3339(const google::protobuf::Timestamp& time);

// Seconds in "1h", "30min", "90s", "2d", "1h30min", "1.5h" or a plain number of seconds
// ("600"). Units: d, h, min (or m), s. nullopt for anything else or a non-finite value; the
// sign is the caller's to check.
std::optional<double> ParseDurationSeconds(std::string_view text);

// "3 d 11 h 24 min", "2 h 5 min", "12 min 30 s", "45 s" (rounded to the last unit shown).
std::string FormatTravelTime(double seconds);

double ToSeconds(const google::protobuf::Duration& duration);
google::protobuf::Duration ToDuration(double seconds);

// An analytic field's own (dimensionless) time: "8.5183".
std::string FormatFieldTime(double field_time);

}  // namespace zermelo::mission_cli
