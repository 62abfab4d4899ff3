# Tests of zermelo-plan: its command run in-process and its batches (plan_test), the real binary's
# exit codes and messages
# (plan_cli_*), and an end-to-end re-flight of its JSON output (plan_refly).

add_executable(plan_test
  plan_batch_test.cc
  plan_command_test.cc
)
target_link_libraries(plan_test PRIVATE
  zermelo_plan_lib zermelo::cli_text zermelo::mission_cli zermelo_test_paths GTest::gtest_main
  GTest::gmock zermelo_warnings)
gtest_discover_tests(plan_test TEST_PREFIX "plan_test." DISCOVERY_TIMEOUT 60)
zermelo_probe_beside(plan_test)  # netCDF-4 loads need the probe program

# zermelo-plan's engine against an in-process server: the same mission, the same plan.
add_executable(plan_local_test local_planner_test.cc eta_spread_local_test.cc)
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

# The client's mission flags (mission_cli/); -q where the error comes from planning, after the
# progress line would have started.
set(jet_case "--forecast|jet|--start|1.2,-2|--goal|8.8,2")
plan_cli(help 0 "--help" STDOUT "Usage: zermelo-plan")
plan_cli(help_typed_flags 0 "--help"
  STDOUT "--forecast FILE\\|jet .*--speed FLOAT \\(m/s\\) .*--grid-m FLOAT \\(m\\) .*--timeout DURATION")
plan_cli(reached_table 0 "${jet_case}|--path|graph" STDOUT "ETA t=8.6493 \\(travel 8.6493, 12 waypoints\\)")
plan_cli(reached_json 0 "${jet_case}|--json" STDOUT "^{\n.*\"outcome\": \"OUTCOME_REACHED\".*}\n$")
plan_cli(reached_csv 0 "${jet_case}|--output|csv" STDOUT "^#,x,y,time,")
plan_cli(start_outside_domain 2 "-q|--forecast|jet|--start|-1,0|--goal|8.8,2"
  STDERR "^zermelo-plan: start: \\(-1, 0\\) is outside the field's domain \\[0, 10\\] x \\[-4, 4\\]\n$")
plan_cli(start_malformed 2 "--forecast|jet|--start|1,2,3|--goal|8.8,2" STDERR "^zermelo-plan: --start: ")
plan_cli(start_trailing_comma 2 "--forecast|jet|--start|1,|--goal|8.8,2" STDERR "^zermelo-plan: --start: ")
plan_cli(start_nan 2 "--forecast|jet|--start|nan,0|--goal|8.8,2" STDERR "^zermelo-plan: --start: ")
plan_cli(goal_inf 2 "--forecast|jet|--start|1,0|--goal|inf,0" STDERR "^zermelo-plan: --goal")
plan_cli(unknown_method 2 "${jet_case}|--method|dijkstra" STDERR "^zermelo-plan: --method: 'dijkstra' is not one of")
# Batch planning: its own flags; the mission's go in the file.
plan_cli(missions_without_out_dir 2 "--missions|m.json"
  STDERR "^zermelo-plan: --out-dir is required")
plan_cli(missions_with_plan_flags 2 "--missions|m.json|--out-dir|o|--forecast|jet"
  STDERR "^zermelo-plan: The following arguments were not expected: .*--forecast.*the file.s defaults")
plan_cli(missions_file_missing 2 "--missions=/nonexistent/m.json|--out-dir|o"
  STDERR "^zermelo-plan: --missions: cannot read '/nonexistent/m.json'")
plan_cli(unknown_forecast 2 "--forecast|gulfstream|--start|1,0|--goal|2,0" STDERR "^zermelo-plan: --forecast: gulfstream: ")
plan_cli(no_forecast 2 "--start|1,0|--goal|2,0" STDERR "^zermelo-plan: --forecast: required")
plan_cli(zero_grid 2 "${jet_case}|--grid-m|0" STDERR "^zermelo-plan: --grid-m: must be > 0")
plan_cli(negative_speed 2 "${jet_case}|--speed|-0.5" STDERR "^zermelo-plan: --speed: must be > 0")
plan_cli(sectors_too_many 2 "${jet_case}|--sectors|4" STDERR "^zermelo-plan: --sectors: ")
plan_cli(unknown_flag 2 "${jet_case}|--bogus" STDERR "^zermelo-plan: unknown flag --bogus")
plan_cli(old_flag_did_you_mean 2 "${jet_case}|--timeout-s|1" STDERR "^zermelo-plan: .*--timeout-s.*--timeout")
plan_cli(missing_value 2 "${jet_case}|--grid-m" STDERR "^zermelo-plan: --grid-m")
plan_cli(missing_goal 2 "--forecast|jet|--start|1.2,-2" STDERR "^zermelo-plan: --goal: give at least one goal")
# Against the jet at a tenth of its speed: no route back (exit 4), the plan printed.
plan_cli(unreachable 4 "--forecast|jet|--start|8.8,2|--goal|1.2,-2|--speed|0.05|--json"
  STDOUT "\"outcome\": \"OUTCOME_UNREACHABLE\"")
# Stopped in the graph search, before any route: no outcome but an error line (exit 5).
plan_cli(stopped 5 "-q|${jet_case}|--timeout|1e-9|--json"
  STDERR "^zermelo-plan: deadline exceeded during the search of leg 1 of 1\n$")
# --help lists the exit codes a script reads, 6 (approximate) among them.
plan_cli(help_exit_codes 0 "--help" STDOUT "Exit codes:.*\n  6  approximate: ")
plan_cli(dive_band_of_analytic 2 "${jet_case}|--dive-to|5" STDERR "^zermelo-plan: --dive-to: forecast 'jet' is analytic")
plan_cli(eta_spread_table 0 "${jet_case}|--eta-spread|20|--spread-current-scale-sd|0|--spread-rotation-sd|0|--spread-time-offset-sd|0.5|--spread-length-m|1"
  STDOUT "ETA spread \\(20 members, seed 1\\): P10 t=[0-9.]+ +P50 t=[0-9.]+ +P90 (t=[0-9.]+|-).*members cannot fly")
plan_cli(eta_spread_json 0 "${jet_case}|--eta-spread|10|--json" STDOUT "\"eta_spread_members\": 10.*\"eta_spread\": {")
plan_cli(eta_spread_over_cap 2 "-q|${jet_case}|--eta-spread|5000"
  STDERR "^zermelo-plan: eta_spread.members: at most 1000 \\(got 5000\\)")
plan_cli(eta_spread_flag_alone 2 "${jet_case}|--spread-seed|4" STDERR "^zermelo-plan: --spread-seed: needs --eta-spread N")

set(rtofs "${PROJECT_SOURCE_DIR}/../shared/data/ocean/wa_RTOFS_global.nc")
if(EXISTS "${rtofs}")
  set(rtofs_case "--forecast|${rtofs}|--start|-125.5,47.5|--goal|-125.6,47.7|--depart|2024-10-29T00:00:00Z")
  plan_cli(forecast_reached_json 0 "${rtofs_case}|--json"
    STDOUT "\"outcome\": \"OUTCOME_REACHED\".*\"waypoints\": \\[\n *{\n *\"arrival\": {\n *\"utc\": \"2024-10-29T00:00:00Z\"\n *},\n *\"position\": {\n *\"geo\": {\n *\"lat_deg\": 47.5,\n *\"lon_deg\": -125.5")
  plan_cli(forecast_table 0 "${rtofs_case}" STDOUT "ETA 2024-[0-9-]+T[0-9:]+Z \\(travel [0-9dhmin ]+, [0-9]+ waypoints\\)")
  plan_cli(forecast_start_on_land 2 "-q|--forecast|${rtofs}|--start|-124.8,48.2|--goal|-125.6,47.7"
    STDERR "^zermelo-plan: start: \\(-124.8, 48.2\\) is on land in wa_RTOFS_global\n$")
  plan_cli(forecast_bad_depart 2 "--forecast|${rtofs}|--start|-125.5,47.5|--goal|-125.6,47.7|--depart|yesterday" STDERR "^zermelo-plan: --depart: 'yesterday' is not an RFC 3339 UTC time")
  plan_cli(forecast_bad_interp 2 "${rtofs_case}|--interp|bilinear,sideways" STDERR "^zermelo-plan: --interp: ")
  plan_cli(forecast_negative_dive 2 "${rtofs_case}|--dive-to|-5" STDERR "^zermelo-plan: --dive-to: ")
endif()
# Mission flags: the path, a second goal, a departure window, the corridor, and their misuse.
plan_cli(smooth_json 0 "${jet_case}|--path|smooth|--json"
  STDOUT "\"outcome\": \"OUTCOME_REACHED\".*\"smoothed_travel_time\": {")
plan_cli(two_goals_table 0 "${jet_case}|--goal|1.2,-2" STDOUT "\\*\n.*\\*\nETA t=")
plan_cli(departure_window_json 0 "-q|${jet_case}|--grid-m|0.8|--window|0,6|--step|1.5|--json"
  STDOUT "\"best_depart\": {\n *\"field_time\": [0-9.e-]+\n *},.*\"samples\": \\[\n *{\n *\"depart\": {\n *\"field_time\": 0")
plan_cli(departure_window_table 0 "-q|${jet_case}|--grid-m|0.8|--window|0,6|--step|1.5" STDOUT "best departure")
plan_cli(corridor_json 0 "${jet_case}|--grid-m|0.2|--corridor-m|1|--json" STDOUT "\"outcome\": \"OUTCOME_REACHED\"")
plan_cli(step_without_window 2 "${jet_case}|--step|1" STDERR "^zermelo-plan: --step requires --window\n$")
plan_cli(window_without_step 2 "${jet_case}|--window|0,6" STDERR "^zermelo-plan: --window requires --step\n$")
plan_cli(window_reversed 2 "${jet_case}|--window|5,1|--step|1" STDERR "^zermelo-plan: --window: END 1 is before BEGIN 5\n$")
plan_cli(corridor_negative 2 "${jet_case}|--corridor-m|-1" STDERR "^zermelo-plan: --corridor-m: must be > 0")
plan_cli(hold_last_of_analytic 2 "-q|${jet_case}|--beyond-forecast|hold-last" STDERR "^zermelo-plan: beyond_forecast: jet is not a forecast\n$")
plan_cli(goto_of_analytic_plan 2 "-q|${jet_case}|-o|${CMAKE_CURRENT_BINARY_DIR}/goto_l10.ma" STDERR "^zermelo-plan: exports\\[0\\]: EXPORT_FORMAT_SLOCUM_GOTO writes lon/lat")
plan_cli(two_documents_on_stdout 2 "${jet_case}|--svg|-|--json" STDERR "^zermelo-plan: --json: standard output is")
plan_cli(svg_of_analytic_plan 0 "${jet_case}|--svg|${CMAKE_CURRENT_BINARY_DIR}/jet.svg" STDOUT "wrote .*jet.svg\n$")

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
  set(l90_case "--forecast|${wcofs}|--start|-124.3,44.7|--goals-file|${slocum}/goto_l90.ma|--grid-m|${l90_grid_m}")
  plan_cli(forecast_goals_file_past_end 4 "${l90_case}" STDOUT "unreachable: no route reaches goals\\[0\\] before the forecast ends at 20[0-9][0-9]-")
  file(MAKE_DIRECTORY ${out})
  # One goto file at -o's path; a plan longer than one file holds goes beside it, named as the
  # server names them.
  plan_cli(forecast_goals_file_hold_last 0
    "-q|${l90_case}|--beyond-forecast|hold-last|-o|${out}/goto_l20.ma|--geojson|${out}/plan.geojson|--kml|${out}/plan.kml|--gpx|${out}/plan.gpx|--csv|${out}/plan.csv|--targets|${out}/targets|--svg|${out}/plan.svg"
    STDOUT "warning: .*forecast ends at .*wrote .*goto_l2[0-9].ma\n.*wrote .*plan.svg\n$")
  plan_cli(forecast_goals_file_short 2 "-q|--forecast|${wcofs}|--start|-124.3,44.7|--goals-file|${slocum}/goto_l00_short.ma"
    STDERR "^zermelo-plan: goals_goto: 'goto_l00_short.ma':[0-9]+: ")
  # A --goal is visited before the file's goals, as `zermelo plan` does.
  plan_cli(forecast_goal_then_goals_file 4 "${l90_case}|--goal|-124.5,44.6|--json" STDOUT "\"outcome\": \"OUTCOME_UNREACHABLE\"")
  plan_cli(forecast_goals_file_stdin_missing 2 "--forecast|${wcofs}|--start|-124.3,44.7|--goals-file|/nonexistent/goto_l01.ma"
    STDERR "^zermelo-plan: --goals-file: ")
endif()
plan_cli(forecast_missing_file 2 "--forecast|/nonexistent/x.nc|--start|0,0|--goal|1,1" STDERR "^zermelo-plan: --forecast: /nonexistent/x.nc: ")

add_executable(plan_refly_test plan_refly_test.cc)
target_link_libraries(plan_refly_test PRIVATE zermelo::core nlohmann_json::nlohmann_json zermelo_warnings)
add_test(NAME plan_refly COMMAND plan_refly_test $<TARGET_FILE:zermelo-plan>)
