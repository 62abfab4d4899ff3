# zermelo_mission_cli: the mission's flags and their text (positions, times, durations) and the
# zermelo.v1 messages they become, shared by `zermelo` and zermelo-plan. Protobuf messages and
# CLI11 only: no gRPC, and of core just the DDMM reader (its own small library).
add_library(zermelo_mission_cli STATIC
  exit_codes.cc
  mission_flags.cc
  position_text.cc
  spread_flags.cc
  time_text.cc
)
add_library(zermelo::mission_cli ALIAS zermelo_mission_cli)
target_include_directories(zermelo_mission_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(zermelo_mission_cli
  PUBLIC zermelo::proto_messages CLI11::CLI11
  PRIVATE zermelo::webb_ddmm zermelo_warnings)
