# zermelo-plan: the offline plan command over core. The pieces live in zermelo_plan_lib so that
# tests/plan can call them; main.cc only chooses between one plan and a batch of them.
add_library(zermelo_plan_lib STATIC
  flag_parsing.cc
  local_planner.cc
  forecast_options.cc
  forecast_output.cc
  mission_flags.cc
  mission_output.cc
  plan_command.cc
  plan_batch.cc
  missions_file.cc
  plan_options.cc
  plan_output.cc
  plan_run.cc
  plan_writers.cc
)
target_link_libraries(zermelo_plan_lib
  PUBLIC zermelo::api zermelo::core nlohmann_json::nlohmann_json
  PRIVATE CLI11::CLI11 zermelo_version zermelo_warnings)

add_executable(zermelo-plan main.cc)
target_link_libraries(zermelo-plan PRIVATE zermelo_plan_lib CLI11::CLI11 zermelo_version
  zermelo_warnings)
zermelo_probe_beside(zermelo-plan)  # the probe program of netCDF-4 files, beside it
