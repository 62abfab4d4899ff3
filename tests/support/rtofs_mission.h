// The README's RTOFS mission as a zermelo.v1 request, for the tests that plan it through the
// service or in-process: from (-125.0, 48.0) into the Strait of Juan de Fuca (-124.3, 48.3),
// leaving 2024-10-29T00:00:00Z at 0.3 m/s through wa_RTOFS_global. The caller sets the grid and
// what else it needs.
#pragma once

#include <cstdint>

#include <google/protobuf/util/time_util.h>

#include "zermelo/v1/mission.pb.h"

namespace zermelo::test_support {

inline constexpr std::int64_t kRtofsDepartUnixS = 1730160000;  // 2024-10-29T00:00:00Z

inline v1::MissionRequest RtofsStraitMission() {
  v1::MissionRequest mission;
  mission.set_forecast_id("wa_RTOFS_global");
  mission.mutable_start()->mutable_geo()->set_lon_deg(-125.0);
  mission.mutable_start()->mutable_geo()->set_lat_deg(48.0);
  auto* goal = mission.add_goals()->mutable_geo();
  goal->set_lon_deg(-124.3);
  goal->set_lat_deg(48.3);
  *mission.mutable_depart()->mutable_utc() =
      google::protobuf::util::TimeUtil::SecondsToTimestamp(kRtofsDepartUnixS);
  mission.set_speed_mps(0.3);
  return mission;
}

}  // namespace zermelo::test_support
