// The client's name for mission_cli/position_text.h (positions in decimal degrees or DDMM),
// which zermelo-plan shares.
#pragma once

#include "mission_cli/position_text.h"

namespace zermelo::client {

using mission_cli::IsDdmmText;
using mission_cli::LonLat;
using mission_cli::ParseLonLat;

}  // namespace zermelo::client
