# zermelo-plan: the client's mission, planned in-process (api/, core) and printed as the client
# prints it (cli_text). The pieces live in zermelo_plan_lib so that tests/plan can call them; main.cc only chooses between one plan and a batch of them.
add_library(zermelo_plan_lib STATIC
  exit_codes.cc
  local_planner.cc
  missions_file.cc
  plan_batch.cc
  plan_command.cc
)
target_link_libraries(zermelo_plan_lib
  PUBLIC zermelo::api zermelo::core nlohmann_json::nlohmann_json
  PRIVATE zermelo::cli_text zermelo::mission_cli CLI11::CLI11 zermelo_version zermelo_warnings)

add_executable(zermelo-plan main.cc)
target_link_libraries(zermelo-plan PRIVATE zermelo_plan_lib CLI11::CLI11 zermelo_version
  zermelo_warnings)
zermelo_probe_beside(zermelo-plan)  # the probe program of netCDF-4 files, beside it
