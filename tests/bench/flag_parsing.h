// Strict parsing of forecast_setup.h's flag values (the benchmarks' scenarios).
// Every rejection is INVALID_ARGUMENT whose message starts with the flag and says why, on one
// line, quoting (a cut-short copy of) what the user typed.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "core/common/format.h"
#include "core/common/status.h"
#include "core/common/vec2.h"
#include "core/search/search.h"

namespace zermelo::bench {

using core::FormatNumber;

// A finite double that is the whole of `text` ("1e-3", "-2"; not "nan", "inf", "1x", " 1").
std::optional<double> ParseFiniteNumber(std::string_view text);
// A base-10 int that is the whole of `text`.
std::optional<int> ParseInt(std::string_view text);
// "X,Y" with two finite numbers and nothing else ("1,2,3", "1,", ",2", "nan,0" are rejected).
std::optional<core::Vec2> ParsePoint(std::string_view text);

// The user's text in quotes, cut short and with control characters replaced.
std::string Quote(std::string_view text);
core::Status FlagError(std::string_view flag, const std::string& reason);

core::Result<double> ParseNumberFlag(std::string_view flag, std::string_view text);
core::Result<double> ParsePositiveFlag(std::string_view flag, std::string_view text);
core::Result<int> ParseSectorsFlag(std::string_view text);                // --sectors, 1..8
core::Result<core::SearchMethod> ParseMethodFlag(std::string_view text);  // --method
core::Result<double> ParseToleranceFlag(std::string_view text);           // --tolerance, (0, 0.1)
core::Result<double> ParseTimeoutFlag(std::string_view text);             // --timeout-s, (0, 1e7]

// The flags both modes share: --tolerance into `cost` (when given), --method into `options` and
// --timeout-s into `timeout_s` (when given), checked in that order.
core::Status ApplySearchFlags(const std::optional<std::string>& tolerance, std::string_view method,
                              const std::optional<std::string>& timeout,
                              core::EdgeCostOptions& cost, core::SearchOptions& options,
                              std::optional<double>& timeout_s);

}  // namespace zermelo::bench
