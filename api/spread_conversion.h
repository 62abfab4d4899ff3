// EtaSpreadOptions (mission.proto) -> core::EtaSpreadOptions, checked at the edge: unset
// optionals take core's defaults (core/spread/error_model.h), and every error names the proto
// field ("eta_spread.members: at most 1000 (got 5000)", "eta_spread.speed_error: must be finite
// and >= 0 (got -0.1)"). gRPC-free: the server and zermelo-plan share it.
#pragma once

#include <optional>

#include "core/common/status.h"
#include "core/spread/eta_spread.h"
#include "zermelo/v1/mission.pb.h"

namespace zermelo::api {

// nullopt when members is 0 (no spread asked for). INVALID_ARGUMENT for members < 0 or above
// `max_members`, an unknown distribution, or a value the model refuses.
core::Result<std::optional<core::EtaSpreadOptions>> ToCoreEtaSpread(
    const zermelo::v1::EtaSpreadOptions& options, int max_members);

}  // namespace zermelo::api
