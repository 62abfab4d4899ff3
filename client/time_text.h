// The client's name for mission_cli/time_text.h (times, durations and travel times as a pilot
// types and reads them), which zermelo-plan shares.
#pragma once

#include "mission_cli/time_text.h"

namespace zermelo::client {

using mission_cli::FormatFieldTime;
using mission_cli::FormatRfc3339;
using mission_cli::FormatTravelTime;
using mission_cli::ParseDurationSeconds;
using mission_cli::ParseNumber;
using mission_cli::ParseRfc3339;
using mission_cli::ToDuration;
using mission_cli::ToSeconds;

}  // namespace zermelo::client
