# Tests of zermelo-plan: its pieces (plan_test), the real binary's exit codes and messages
# (plan_cli_*), and an end-to-end re-flight of its JSON output (plan_refly).

add_executable(plan_test
  forecast_plan_test.cc
  plan_batch_test.cc
  plan_options_test.cc
  plan_output_test.cc
  ${PROJECT_SOURCE_DIR}/tests/bench/refly.cc
)
target_link_libraries(plan_test PRIVATE
  zermelo_plan_lib zermelo_test_paths Boost::headers GTest::gtest_main GTest::gmock zermelo_warnings)
gtest_discover_tests(plan_test TEST_PREFIX "plan_test." DISCOVERY_TIMEOUT 60)
zermelo_probe_beside(plan_test)  # netCDF-4 loads need the probe program

# zermelo-plan's engine against an in-process server: the same mission, the same plan.
add_executable(plan_local_test local_planner_test.cc)
target_link_libraries(plan_local_test PRIVATE
  zermelo_plan_lib zermelo_server_lib zermelo_test_paths GTest::gtest_main zermelo_warnings)
gtest_discover_tests(plan_local_test TEST_PREFIX "plan_local_test." DISCOVERY_TIMEOUT 60)
zermelo_probe_beside(plan_local_test)

# plan_cli(NAME RC ARGS [STDOUT regex] [STDERR regex]): run zermelo-plan with ARGS ('|'-separated).
function(plan_cli name rc args)
  cmake_parse_arguments(PARSE_ARGV 3 CLI "" "STDOUT;STDERR" "")
  set(defines -DBIN=$<TARGET_FILE:zermelo-plan> -DARGS=${args} -DEXPECT_RC=${rc})
  if(DEFINED CLI_STDOUT)
    list(APPEND defines -DSTDOUT_REGEX=${CLI_STDOUT})
  endif()
  if(DEFINED CLI_STDERR)
    list(APPEND defines -DSTDERR_REGEX=${CLI_STDERR})
  endif()
  add_test(NAME plan_cli_${name}
    COMMAND ${CMAKE_COMMAND} ${defines} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.cmake)
endfunction()

set(jet_case "--start|1.2,-2|--goal|8.8,2")
plan_cli(help 0 "--help" STDOUT "Usage: zermelo-plan")
plan_cli(help_typed_flags 0 "--help"
  STDOUT "--speed FLOAT .*--timeout-s FLOAT \\(s\\).*--grid-m FLOAT \\(m\\)=2000")
plan_cli(reached_table 0 "${jet_case}" STDOUT "outcome reached, travel time 8.6")
plan_cli(reached_json 0 "${jet_case}|--json" STDOUT "^{.*\"outcome\":\"reached\".*}\n$")
plan_cli(start_outside_domain 2 "--start|-1,0|--goal|8.8,2"
  STDERR "^zermelo-plan: --start: \\(-1, 0\\) is outside the field's domain \\[0, 10\\] x \\[-4, 4\\]\n$")
plan_cli(start_malformed 2 "--start|1,2,3|--goal|8.8,2" STDERR "^zermelo-plan: --start: ")
plan_cli(start_trailing_comma 2 "--start|1,|--goal|8.8,2" STDERR "^zermelo-plan: --start: ")
plan_cli(start_nan 2 "--start|nan,0|--goal|8.8,2" STDERR "^zermelo-plan: --start: ")
plan_cli(goal_inf 2 "--start|1,0|--goal|inf,0" STDERR "^zermelo-plan: --goal: ")
plan_cli(unknown_method 2 "${jet_case}|--method|dijkstra" STDERR "^zermelo-plan: --method: unknown method")
# Batch planning (--missions): its own flags only; the missions' flags go in the file.
plan_cli(missions_without_out_dir 2 "--missions|m.json"
  STDERR "^zermelo-plan: --out-dir is required")
plan_cli(missions_with_plan_flags 2 "--missions|m.json|--out-dir|o|--field|jet"
  STDERR "^zermelo-plan: The following arguments were not expected: .*--field.*the file.s defaults")
plan_cli(missions_file_missing 2 "--missions=/nonexistent/m.json|--out-dir|o"
  STDERR "^zermelo-plan: --missions: cannot read '/nonexistent/m.json'")
plan_cli(unknown_field 2 "${jet_case}|--field|gulfstream" STDERR "^zermelo-plan: --field: unknown field")
plan_cli(zero_grid 2 "${jet_case}|--grid|0" STDERR "^zermelo-plan: --grid: must be positive")
plan_cli(negative_speed 2 "${jet_case}|--speed|-0.5" STDERR "^zermelo-plan: --speed: must be positive")
plan_cli(sectors_too_many 2 "${jet_case}|--sectors|9" STDERR "^zermelo-plan: --sectors: ")
plan_cli(unknown_flag 2 "${jet_case}|--bogus" STDERR "^zermelo-plan: .*--bogus")
plan_cli(missing_value 2 "${jet_case}|--grid" STDERR "^zermelo-plan: --grid")
plan_cli(missing_goal 2 "--start|1.2,-2" STDERR "^zermelo-plan: --goal is required")
plan_cli(unreachable 3 "--field|uniform:1,0|--start|8,0|--goal|2,0|--json"
  STDOUT "\"outcome\":\"unreachable\".*\"waypoints\":\\[\\]")
# Stopped in the graph search, before any route: no outcome but an error line (exit 4).
plan_cli(stopped 4 "${jet_case}|--timeout-s|1e-9|--json"
  STDERR "^zermelo-plan: deadline exceeded during the search of leg 1 of 1\n$")
# --help lists the exit codes a script reads, 6 (approximate) among them.
plan_cli(help_exit_codes 0 "--help" STDOUT "Exit codes:.*\n  6  approximate: ")

# Forecast mode: mode mixing needs no file; the rest runs where ../shared/data/ocean exists.
plan_cli(grid_m_without_forecast 2 "${jet_case}|--grid-m|2000" STDERR "^zermelo-plan: --grid-m: needs --forecast\n$")
set(rtofs "${PROJECT_SOURCE_DIR}/../shared/data/ocean/wa_RTOFS_global.nc")
if(EXISTS "${rtofs}")
  set(rtofs_case "--forecast|${rtofs}|--start|-125.5,47.5|--goal|-125.6,47.7|--depart|2024-10-29T00:00:00Z")
  plan_cli(forecast_reached_json 0 "${rtofs_case}|--json"
    STDOUT "\"outcome\":\"reached\".*\"waypoints\":\\[{\"lon\":-125.5,\"lat\":47.5,\"time\":\"2024-10-29T00:00:00Z\"")
  plan_cli(forecast_table 0 "${rtofs_case}" STDOUT "outcome reached, travel time [0-9.]+ h, ETA 2024-")
  plan_cli(forecast_with_grid 2 "${rtofs_case}|--grid|0.4" STDERR "^zermelo-plan: --grid: not used with --forecast\n$")
  plan_cli(forecast_start_on_land 2 "--forecast|${rtofs}|--start|-124.8,48.2|--goal|-125.6,47.7"
    STDERR "^zermelo-plan: --start: \\(-124.8, 48.2\\) is on land in wa_RTOFS_global.nc\n$")
  plan_cli(forecast_bad_depart 2 "--forecast|${rtofs}|--start|-125.5,47.5|--goal|-125.6,47.7|--depart|yesterday" STDERR "^zermelo-plan: --depart: expected an RFC 3339 time")
  plan_cli(forecast_bad_interp 2 "${rtofs_case}|--interp|bilinear,akima" STDERR "^zermelo-plan: --interp: expected SPACE,DEPTH,TIME")
  plan_cli(forecast_negative_dive 2 "${rtofs_case}|--dive-to|-5" STDERR "^zermelo-plan: --dive-to: ")
endif()
# Mission flags: smoothing, a second goal, a departure window, the corridor, and their misuse.
plan_cli(smooth_json 0 "${jet_case}|--smooth|--json"
  STDOUT "\"smooth\":true.*\"outcome\":\"reached\".*\"smoothing\":{\"graph_waypoints\":")
plan_cli(two_goals_table 0 "${jet_case}|--goal|1.2,-2|--smooth" STDOUT "\\(goal\\)\n.*outcome reached")
plan_cli(depart_window_json 0 "${jet_case}|--grid|0.8|--depart-window|0,6|--depart-step|1.5|--json"
  STDOUT "\"departure\":{\"best\":[0-9.e-]+,\"best_travel_time\":[0-9.e-]+,\"samples\":\\[{\"depart\":0")
plan_cli(corridor_json 0 "${jet_case}|--grid|0.2|--corridor|1|--json" STDOUT "\"corridor\":1.0,.*\"outcome\":\"reached\"")
plan_cli(depart_step_without_window 2 "${jet_case}|--depart-step|1" STDERR "^zermelo-plan: --depart-step: needs --depart-window\n$")
plan_cli(depart_window_reversed 2 "${jet_case}|--depart-window|5,1|--depart-step|1" STDERR "^zermelo-plan: --depart-window: B is before A\n$")
plan_cli(corridor_negative 2 "${jet_case}|--corridor|-1" STDERR "^zermelo-plan: --corridor: must be positive")
plan_cli(hold_last_without_forecast 2 "${jet_case}|--beyond-forecast|hold-last" STDERR "^zermelo-plan: --beyond-forecast: needs --forecast\n$")
plan_cli(goto_of_analytic_plan 2 "${jet_case}|--write-goto|${CMAKE_CURRENT_BINARY_DIR}/goto_l10.ma" STDERR "^zermelo-plan: --write-goto: ")
plan_cli(goto_misnamed 2 "${jet_case}|--write-goto|${CMAKE_CURRENT_BINARY_DIR}/route.txt" STDERR "^zermelo-plan: --write-goto: the file must be named goto_lNN.ma")
plan_cli(svg_of_analytic_plan 0 "${jet_case}|--smooth|--svg|${CMAKE_CURRENT_BINARY_DIR}/jet.svg" STDOUT "wrote .*jet.svg\n$")

# A pilot's goto list re-planned through WCOFS (four hourly steps: the mission needs hold-last).
set(wcofs "${PROJECT_SOURCE_DIR}/../shared/data/ocean/WCOFS_subset.nc")
set(slocum "${PROJECT_SOURCE_DIR}/../shared/data/slocum")
if(EXISTS "${wcofs}")
  set(out "${CMAKE_CURRENT_BINARY_DIR}/l90")
  # Under the sanitizers (10 to 30 times slower) the same mission on a graph twice as coarse.
  if(ZERMELO_SANITIZE)
    set(l90_grid_m 8000)
  else()
    set(l90_grid_m 4000)
  endif()
  set(l90_case "--forecast|${wcofs}|--start|-124.3,44.7|--goals-file|${slocum}/goto_l90.ma|--smooth|--grid-m|${l90_grid_m}")
  plan_cli(forecast_goals_file_past_end 3 "${l90_case}" STDOUT "reason: no route reaches goals\\[0\\] before the forecast ends at 20[0-9][0-9]-")
  file(MAKE_DIRECTORY ${out})
  plan_cli(forecast_goals_file_hold_last 0
    "${l90_case}|--beyond-forecast|hold-last|--write-goto|${out}/goto_l20.ma|--geojson|${out}/plan.geojson|--kml|${out}/plan.kml|--gpx|${out}/plan.gpx|--csv|${out}/plan.csv|--targets|${out}/targets|--svg|${out}/plan.svg"
    STDOUT "warning: the forecast ends at .*wrote .*goto_l20.ma\n.*wrote .*plan.svg\n$")
  plan_cli(forecast_goals_file_short 2 "--forecast|${wcofs}|--start|-124.3,44.7|--goals-file|${slocum}/goto_l00_short.ma"
    STDERR "^zermelo-plan: --goals-file: .*goto_l00_short.ma")
  plan_cli(forecast_goal_and_goals_file 2 "${l90_case}|--goal|-124.5,44.6" STDERR "^zermelo-plan: --goal: not used with --goals-file\n$")
endif()
plan_cli(forecast_missing_file 2 "--forecast|/nonexistent/x.nc|--start|0,0|--goal|1,1" STDERR "^zermelo-plan: --forecast: ")

add_executable(plan_refly_test plan_refly_test.cc)
target_link_libraries(plan_refly_test PRIVATE zermelo::core nlohmann_json::nlohmann_json zermelo_warnings)
add_test(NAME plan_refly COMMAND plan_refly_test $<TARGET_FILE:zermelo-plan>)
