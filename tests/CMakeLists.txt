find_package(GTest REQUIRED)
find_package(LibXml2 REQUIRED)
include(GoogleTest)

# Unit and oracle tests of the core library. Each *_test.cc listed here is one suite.
# The generated hard-case set of the meandering jet (issue 15), shared by tests and benchmarks.
add_library(zermelo_jet_hard_cases STATIC support/jet_hard_cases.cc)
target_include_directories(zermelo_jet_hard_cases PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(zermelo_jet_hard_cases PUBLIC zermelo::core PRIVATE zermelo_warnings)

add_executable(core_test
  core/analytic_fields_test.cc
  core/axis_interpolation_test.cc
  core/cf_time_test.cc
  core/decoded_size_test.cc
  core/classic_extent_test.cc
  core/corridor_obstacles_test.cc
  core/corridor_search_test.cc
  core/departure_search_jet_test.cc
  core/departure_search_test.cc
  core/dive_profile_test.cc
  core/edge_cost_breaks_test.cc
  core/edge_cost_creep_test.cc
  core/edge_cost_test.cc
  core/eta_spread_test.cc
  core/homing_test.cc
  core/export_csv_test.cc
  core/export_geojson_test.cc
  core/export_gpx_test.cc
  core/export_kml_test.cc
  core/export_plan_check_test.cc
  core/export_seaglider_targets_test.cc
  core/export_slocum_goto_test.cc
  core/export_svg_test.cc
  core/export_webb_ddmm_test.cc
  core/file_bytes_test.cc
  core/file_identity_test.cc
  core/forecast_memory_test.cc
  core/format_test.cc
  core/grid_graph_test.cc
  core/grid_locator_test.cc
  core/jet_hard_cases_test.cc
  core/jet_hard_search_test.cc
  core/keep_out_geojson_test.cc
  core/keep_out_mission_test.cc
  core/gridded_field_schemes_test.cc
  core/gridded_field_test.cc
  core/land_obstacles_test.cc
  core/local_frame_test.cc
  core/mission_limits_test.cc
  core/metadata_probe_test.cc
  core/mission_outcome_test.cc
  core/mission_test.cc
  core/model_comparison_test.cc
  core/netcdf_curvilinear_test.cc
  core/netcdf_reader_test.cc
  core/roms_vertical_test.cc
  core/reference_time_test.cc
  core/route_leg_flight_test.cc
  core/route_refinement_control_test.cc
  core/route_refinement_test.cc
  core/route_smoothing_test.cc
  core/safe_text_test.cc
  core/sample_currents_test.cc
  core/search_reference_test.cc
  core/search_test.cc
  core/status_macros_test.cc
  core/status_test.cc
  core/thread_pool_test.cc
  core/trajectory_legs_test.cc
  core/travel_time_curve_test.cc
  core/usable_cpus_test.cc
  core/utc_time_test.cc
  core/velocity_records_test.cc
  core/water_limits_test.cc
  core/bathymetry_test.cc
  core/zermelo_shooting_test.cc
  bench/refly.cc
)
target_link_libraries(core_test PRIVATE zermelo::core Boost::headers GTest::gtest_main GTest::gmock zermelo_warnings
  nlohmann_json::nlohmann_json LibXml2::LibXml2 netCDF::netcdf ${GeographicLib_LIBRARIES})
gtest_discover_tests(core_test DISCOVERY_TIMEOUT 60)

# Forecast test files: tests/data/*.cdl -> .nc at build time with ncgen, plus a truncated copy.
find_program(NCGEN ncgen REQUIRED)
set(ZERMELO_TEST_NC_DIR ${CMAKE_CURRENT_BINARY_DIR}/data)
set(forecast_test_files)
foreach(name forecast_packed forecast_lon360 forecast_depth_up forecast_no_velocity forecast_roms_cgrid
    forecast_polar_cf forecast_polar_km forecast_polar_bad_proj forecast_polar_mismatch
    forecast_roms_sigma forecast_ridge forecast_cycle_attribute forecast_cycle_origin bathy_ridge)
  add_custom_command(OUTPUT ${ZERMELO_TEST_NC_DIR}/${name}.nc
    COMMAND ${CMAKE_COMMAND} -E make_directory ${ZERMELO_TEST_NC_DIR}
    COMMAND ${NCGEN} -o ${ZERMELO_TEST_NC_DIR}/${name}.nc ${CMAKE_CURRENT_SOURCE_DIR}/data/${name}.cdl
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/${name}.cdl VERBATIM)
  list(APPEND forecast_test_files ${ZERMELO_TEST_NC_DIR}/${name}.nc)
endforeach()
# Variants of forecast_roms_sigma, each "suffix=sed script": without one of the variables the
# sigma-to-depth conversion needs (the lines marked "drop-NAME"), with an unsupported Vtransform,
# with an s_rho standard_name that contradicts Vtransform, and with a sea floor 1e30 m deep.
foreach(variant
    "no_Cs_r=/drop-Cs_r$/d" "no_hc=/drop-hc$/d" "no_Vtransform=/drop-Vtransform$/d" "no_h=/drop-h$/d"
    "vtransform3=s/Vtransform = 1 ;/Vtransform = 3 ;/"
    "g2_name=s/ocean_s_coordinate_g1/ocean_s_coordinate_g2/"
    "h_1e30=s/h = 5, 5, 5, 5, 5, 30,/h = 5, 5, 5, 5, 5, 1e30,/")
  string(FIND "${variant}" "=" at)
  string(SUBSTRING "${variant}" 0 ${at} suffix)
  math(EXPR at "${at} + 1")
  string(SUBSTRING "${variant}" ${at} -1 script)
  set(out ${ZERMELO_TEST_NC_DIR}/forecast_roms_sigma_${suffix})
  add_custom_command(OUTPUT ${out}.nc
    COMMAND ${CMAKE_COMMAND} -E make_directory ${ZERMELO_TEST_NC_DIR}
    COMMAND sh -c "sed '${script}' '${CMAKE_CURRENT_SOURCE_DIR}/data/forecast_roms_sigma.cdl' > '${out}.cdl'"
    COMMAND ${NCGEN} -o ${out}.nc ${out}.cdl
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/forecast_roms_sigma.cdl VERBATIM)
  list(APPEND forecast_test_files ${out}.nc)
endforeach()
# forecast_ridge without its bathymetry variable: the floor from the deepest water level alone.
set(out ${ZERMELO_TEST_NC_DIR}/forecast_ridge_no_bathy)
add_custom_command(OUTPUT ${out}.nc
  COMMAND ${CMAKE_COMMAND} -E make_directory ${ZERMELO_TEST_NC_DIR}
  COMMAND sh -c "sed '/drop-bathy$/d' '${CMAKE_CURRENT_SOURCE_DIR}/data/forecast_ridge.cdl' > '${out}.cdl'"
  COMMAND ${NCGEN} -o ${out}.nc ${out}.cdl
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/forecast_ridge.cdl VERBATIM)
list(APPEND forecast_test_files ${out}.nc)
# Variants of forecast_roms_cgrid with coordinates no grid can have (a fuzz finding: latitudes
# of 1e175 loaded): one latitude past the pole, one longitude past 360.
foreach(variant
    "lat_beyond_pole=s/lat_rho = 0, 0.1,/lat_rho = 0, 90.5,/"
    "lon_beyond_360=s/lon_rho = 0, 0,/lon_rho = 0, 1e3,/")
  string(FIND "${variant}" "=" at)
  string(SUBSTRING "${variant}" 0 ${at} suffix)
  math(EXPR at "${at} + 1")
  string(SUBSTRING "${variant}" ${at} -1 script)
  set(out ${ZERMELO_TEST_NC_DIR}/forecast_roms_cgrid_${suffix})
  add_custom_command(OUTPUT ${out}.nc
    COMMAND ${CMAKE_COMMAND} -E make_directory ${ZERMELO_TEST_NC_DIR}
    COMMAND sh -c "sed '${script}' '${CMAKE_CURRENT_SOURCE_DIR}/data/forecast_roms_cgrid.cdl' > '${out}.cdl'"
    COMMAND ${NCGEN} -o ${out}.nc ${out}.cdl
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/forecast_roms_cgrid.cdl VERBATIM)
  list(APPEND forecast_test_files ${out}.nc)
endforeach()
add_custom_command(OUTPUT ${ZERMELO_TEST_NC_DIR}/forecast_truncated.nc
  COMMAND ${NCGEN} -k nc4 -o ${ZERMELO_TEST_NC_DIR}/forecast_packed4.nc ${CMAKE_CURRENT_SOURCE_DIR}/data/forecast_packed.cdl
  COMMAND sh -c "head -c 1000 forecast_packed4.nc > forecast_truncated.nc"
  WORKING_DIRECTORY ${ZERMELO_TEST_NC_DIR}
  DEPENDS ${ZERMELO_TEST_NC_DIR}/forecast_packed.nc VERBATIM)
list(APPEND forecast_test_files ${ZERMELO_TEST_NC_DIR}/forecast_truncated.nc)
# Classic-format copies of forecast_packed (CDF-1, CDF-2 64-bit offset, CDF-5; "_rec" with time
# unlimited, so u and v are record variables), each whole and one byte short ("_short"): netCDF-C
# reads past the end of a classic file as zeros, so only the reader's size check refuses them.
foreach(kind 1 2 5)
  foreach(layout fixed rec)
    set(out ${ZERMELO_TEST_NC_DIR}/forecast_packed_cdf${kind}_${layout})
    add_custom_command(OUTPUT ${out}.nc ${out}_short.nc
      COMMAND ${CMAKE_COMMAND} -E make_directory ${ZERMELO_TEST_NC_DIR}
      COMMAND sh -c "if [ ${layout} = rec ]; then sed 's/time = 2 ;/time = UNLIMITED ;/'; else cat; fi < '${CMAKE_CURRENT_SOURCE_DIR}/data/forecast_packed.cdl' > '${out}.cdl'"
      COMMAND ${NCGEN} -k ${kind} -o ${out}.nc ${out}.cdl
      COMMAND sh -c "head -c $(( $(wc -c < '${out}.nc') - 1 )) '${out}.nc' > '${out}_short.nc'"
      DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/forecast_packed.cdl VERBATIM)
    list(APPEND forecast_test_files ${out}.nc ${out}_short.nc)
  endforeach()
endforeach()
# Variants of forecast_packed, each "suffix=sed script": time axes outside 1900..2199 (3e300 hours,
# and 1.9 million hours before 2024), a scale_factor that makes u 1e36 m/s, and u without its
# _FillValue attribute (its raw -32767 is then netCDF's default short fill: still no data).
foreach(variant
    "time_3e300=s/time = 0, 6 ;/time = 0, 3e300 ;/" "time_1807=s/time = 0, 6 ;/time = -1900000, 6 ;/"
    "u_1e36=s/u:scale_factor = 0.001 ;/u:scale_factor = 1e34 ;/" "u_no_fill_attr=/u:_FillValue/d")
  string(FIND "${variant}" "=" at)
  string(SUBSTRING "${variant}" 0 ${at} suffix)
  math(EXPR at "${at} + 1")
  string(SUBSTRING "${variant}" ${at} -1 script)
  set(out ${ZERMELO_TEST_NC_DIR}/forecast_packed_${suffix})
  add_custom_command(OUTPUT ${out}.nc
    COMMAND ${CMAKE_COMMAND} -E make_directory ${ZERMELO_TEST_NC_DIR}
    COMMAND sh -c "sed '${script}' '${CMAKE_CURRENT_SOURCE_DIR}/data/forecast_packed.cdl' > '${out}.cdl'"
    COMMAND ${NCGEN} -o ${out}.nc ${out}.cdl
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/forecast_packed.cdl VERBATIM)
  list(APPEND forecast_test_files ${out}.nc)
endforeach()
# The review's case: a small netCDF-4 file whose header declares a 20000 x 4000 grid (no data).
set(out ${ZERMELO_TEST_NC_DIR}/forecast_huge_grid)
add_custom_command(OUTPUT ${out}.nc
  COMMAND ${CMAKE_COMMAND} -E make_directory ${ZERMELO_TEST_NC_DIR}
  COMMAND sh -c "sh '${CMAKE_CURRENT_SOURCE_DIR}/data/huge_grid.sh' 20000 4000 > '${out}.cdl'"
  COMMAND ${NCGEN} -k nc4 -o ${out}.nc ${out}.cdl
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/huge_grid.sh VERBATIM)
list(APPEND forecast_test_files ${out}.nc)
# A dimension one point longer than core's kMaxAxisPoints (decoded_size.h).
set(out ${ZERMELO_TEST_NC_DIR}/forecast_long_axis)
add_custom_command(OUTPUT ${out}.nc
  COMMAND ${CMAKE_COMMAND} -E make_directory ${ZERMELO_TEST_NC_DIR}
  COMMAND sh -c "sh '${CMAKE_CURRENT_SOURCE_DIR}/data/huge_grid.sh' 2 200001 > '${out}.cdl'"
  COMMAND ${NCGEN} -k nc4 -o ${out}.nc ${out}.cdl
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/huge_grid.sh VERBATIM)
list(APPEND forecast_test_files ${out}.nc)
add_custom_target(forecast_test_data DEPENDS ${forecast_test_files})
add_dependencies(core_test forecast_test_data)

# The data folders, compiled into one small source: every other test source stays free of
# absolute paths, so that a clone in another folder compiles it to the same object (ccache hits).
add_library(zermelo_test_paths STATIC support/test_paths.cc)
target_compile_definitions(zermelo_test_paths PRIVATE
  ZERMELO_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
  ZERMELO_TEST_NC_DIR="${ZERMELO_TEST_NC_DIR}"
  ZERMELO_TEST_CDL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  ZERMELO_DEPLOY_DIR="${PROJECT_SOURCE_DIR}/deploy"
  ZERMELO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(zermelo_test_paths PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(zermelo_test_paths PRIVATE zermelo_warnings)
target_link_libraries(core_test PRIVATE zermelo_test_paths zermelo_jet_hard_cases)

# Real programs run by tests: a child-process helper and the binaries' paths (compiled into
# binary_paths.cc alone, like test_paths.cc).
add_library(zermelo_test_process STATIC support/binary_paths.cc support/child_process.cc)
target_compile_definitions(zermelo_test_process PRIVATE
  ZERMELO_SERVER_BIN="$<TARGET_FILE:zermelo-server>" ZERMELO_CLIENT_BIN="$<TARGET_FILE:zermelo>")
target_include_directories(zermelo_test_process PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(zermelo_test_process PRIVATE zermelo_warnings)

# TLS certificates and keys made at run time (OpenSSL), for the server's and the client's tests.
find_package(OpenSSL REQUIRED)
add_library(zermelo_test_pem STATIC support/test_pem.cc)
target_include_directories(zermelo_test_pem PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(zermelo_test_pem PUBLIC OpenSSL::Crypto PRIVATE zermelo_warnings)

# Core must stay free of gRPC and protobuf (DESIGN.md): grep its sources for their headers.
add_test(NAME core_has_no_grpc
  COMMAND sh -c "! grep -rEn '#include *[<\"](grpc|grpcpp|google/protobuf)' '${PROJECT_SOURCE_DIR}/core'")

# api/ (the conversions zermelo-plan shares with the server) and mission_cli/ (the mission flags
# both CLIs take) link protobuf's messages, never gRPC.
# client/'s zermelo_cli_text (its sources, from client/CMakeLists.txt) is zermelo-plan's too.
get_target_property(cli_text_sources zermelo_cli_text SOURCES)
set(cli_text_files)
foreach(source IN LISTS cli_text_sources)
  string(REGEX REPLACE "\\.cc$" "" stem "${source}")
  list(APPEND cli_text_files "'${PROJECT_SOURCE_DIR}/client/${stem}.cc'"
    "'${PROJECT_SOURCE_DIR}/client/${stem}.h'")
endforeach()
list(JOIN cli_text_files " " cli_text_files)
add_test(NAME vocabulary_has_no_grpc
  COMMAND sh -c "! grep -rEn '#include *[<\"](grpc|grpcpp)|grpc\\.pb\\.h' '${PROJECT_SOURCE_DIR}/api' '${PROJECT_SOURCE_DIR}/mission_cli' ${cli_text_files}")

# The layers (README.md, "Structure"): every #include of core/, api/, mission_cli/, plan/,
# server/, client/ and rpc/ against the allowed-include table of scripts/check_layers.py; a header
# from a layer above fails.
find_program(DEBIAN_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME include_layers
  COMMAND ${DEBIAN_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/check_layers.py ${PROJECT_SOURCE_DIR})

# scripts/tidy_cached.py (CI's clang-tidy and its result cache) on a one-file project of its own.
add_test(NAME tidy_cache
  COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/tidy_cached_test.py
    ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/tidy_cache)
# The static analyzer's mode for tests/ against planted bugs (scripts/tidy_cached.py).
add_test(NAME analyzer_modes
  COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/analyzer_modes_test.py
    ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/analyzer_modes)

add_subdirectory(bench)
add_subdirectory(plan)

# Tests of the server library (tests/server/*_test.cc).
add_executable(server_test
  server/auth_test.cc
  server/compare_forecasts_test.cc
  server/connection_settings_test.cc
  server/error_details_test.cc
  server/field_paths_test.cc
  server/forecast_cache_reload_test.cc
  server/forecast_cache_test.cc
  server/forecast_cycle_test.cc
  server/forecast_catalog_test.cc
  server/health_listener_test.cc
  server/forecast_loading_test.cc
  server/forecast_pages_test.cc
  server/hostile_request_test.cc
  server/log_format_test.cc
  server/planner_service_test.cc
  server/bathymetry_service_test.cc
  server/prometheus_metrics_test.cc
  server/request_id_service_test.cc
  server/request_id_test.cc
  server/result_conversion_test.cc
  server/server_config_test.cc
  server/service_metrics_test.cc
  server/status_mapping_test.cc
  server/tls_files_test.cc
  server/unparsed_request_log_test.cc
  server/work_queue_test.cc
)
# Reflection: health_listener_test's control server has it, as zermelo-server's main one does.
# The client library too: result_conversion_test checks that the CLI reads core's enum names.
target_link_libraries(server_test PRIVATE zermelo_server_lib zermelo_client_lib zermelo_test_paths
  zermelo_test_pem
  gRPC::grpc++_reflection GTest::gtest_main zermelo_warnings nlohmann_json::nlohmann_json)
add_dependencies(server_test forecast_test_data)
# netCDF-4 loads look for the probe program beside the test (core/CMakeLists.txt).
zermelo_probe_beside(core_test server_test)
gtest_discover_tests(server_test DISCOVERY_TIMEOUT 60)

# The real zermelo-server process (signals, a busy port, TLS files, --help), with the real CLI.
add_executable(server_process_test server/log_process_test.cc server/server_process_test.cc
  server/side_listeners_process_test.cc)
target_link_libraries(server_process_test PRIVATE zermelo_test_process zermelo_test_pem
  GTest::gtest_main zermelo_warnings nlohmann_json::nlohmann_json)
add_dependencies(server_process_test zermelo-server zermelo)
gtest_discover_tests(server_process_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# The command-line client (client/), against a fake Planner service; it never sees core.
add_executable(client_test
  client/client_flags_test.cc
  client/eta_spread_output_test.cc
  client/commands_test.cc
  client/cycle_text_test.cc
  client/exit_codes_test.cc
  client/load_balancing_test.cc
  client/output_files_test.cc
  client/parse_errors_test.cc
  client/plan_table_test.cc
  client/position_text_test.cc
  client/server_target_test.cc
  client/service_config_test.cc
  client/shown_text_test.cc
  client/stream_retry_test.cc
  client/time_text_test.cc)
# zermelo_plan_lib: the shared flag table (commands_test.cc) reads the same flags through zermelo-plan.
target_link_libraries(client_test PRIVATE zermelo_client_lib zermelo_plan_lib zermelo_test_pem
  GTest::gtest_main zermelo_warnings)
gtest_discover_tests(client_test TEST_PREFIX "client." DISCOVERY_TIMEOUT 60)

# The CLI conventions all three binaries share (plan/check_cli.cmake runs one and checks it).
foreach(binary zermelo zermelo-plan zermelo-server)
  add_test(NAME cli_version_${binary}
    COMMAND ${CMAKE_COMMAND} -DBIN=$<TARGET_FILE:${binary}> -DARGS=--version -DEXPECT_RC=0
      "-DSTDOUT_REGEX=^${binary} ${PROJECT_VERSION}\n$"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/plan/check_cli.cmake)
endforeach()
add_test(NAME cli_completion
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/client/completion_check.sh $<TARGET_FILE:zermelo>)
# Numeric flags are typed with their unit in --help (FLOAT (s), not TEXT).
add_test(NAME cli_typed_flags_zermelo-server
  COMMAND ${CMAKE_COMMAND} -DBIN=$<TARGET_FILE:zermelo-server> -DARGS=--help -DEXPECT_RC=0
    "-DSTDOUT_REGEX=--cache-bytes BYTES.*--max-deadline FLOAT \\(s\\)=600"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/plan/check_cli.cmake)

# The core headers the client (and the mission flags it shares, mission_cli/) may use: safe_text,
# format and webb_ddmm, each linked as its own small library, and the mission defaults (constants).
add_test(NAME client_has_no_core
  COMMAND sh -c "! grep -rEn '#include *\"core/' '${PROJECT_SOURCE_DIR}/client' '${PROJECT_SOURCE_DIR}/mission_cli' | grep -Ev '#include \"core/(common/safe_text|common/format|formats/webb_ddmm|mission/mission_defaults).h\"$'")

# The helpers the server and the CLI share (rpc/).
add_executable(rpc_test rpc/grpc_code_name_test.cc)
target_link_libraries(rpc_test PRIVATE zermelo_rpc GTest::gtest_main zermelo_warnings)
gtest_discover_tests(rpc_test DISCOVERY_TIMEOUT 60)

# End to end: the real zermelo-server driven by the real zermelo CLI over loopback.
add_test(NAME e2e_cli_server
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/cli_server_e2e.sh $<TARGET_FILE:zermelo-server>
    $<TARGET_FILE:zermelo> ${PROJECT_SOURCE_DIR}/../shared/data/ocean
    ${PROJECT_SOURCE_DIR}/../shared/data/slocum ${CMAKE_CURRENT_BINARY_DIR}/e2e)

# An independent client: Debian's python3-grpcio and python3-grpc-tools against zermelo-server.
add_test(NAME python_grpc_client
  COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/python/planner_client_test.py
    $<TARGET_FILE:zermelo-server> ${PROJECT_SOURCE_DIR}/proto ${ZERMELO_GOOGLEAPIS_DIR}
    ${CMAKE_CURRENT_BINARY_DIR}/python)
# A real Prometheus (Debian's prometheus) scraping the server's /metrics every second and queried
# through its HTTP API; skipped (exit 77) when /usr/bin/prometheus is not installed.
add_test(NAME prometheus_scrape
  COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/metrics/prometheus_scrape_test.py
    $<TARGET_FILE:zermelo-server> $<TARGET_FILE:zermelo> ${CMAKE_CURRENT_BINARY_DIR}/prometheus)
set_tests_properties(prometheus_scrape PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 COST 500)
# Under the sanitizers the real binaries run several times slower than the per-test default allows.
# They are the longest tests: a high COST starts them first under ctest -j, so that they do not
# run alone at the end (ctest has no timings of its own on a fresh build tree).
set_tests_properties(e2e_cli_server python_grpc_client PROPERTIES TIMEOUT 900 COST 1000)
if(ZERMELO_SANITIZE)
  set_tests_properties(e2e_cli_server PROPERTIES ENVIRONMENT ZERMELO_E2E_GRID_M=8000)
endif()

# Soak and faults (issue 14): the real zermelo-server under mixed traffic and injected faults,
# driven by Python's grpcio (tests/soak/). The soak here is short: it judges status codes, the
# answers, health within 1 s and a clean exit, and reports (without judging) RSS, which a short
# run cannot judge; `scripts/soak.sh` runs the 10-minute soak that judges RSS growth too.
set(soak_seconds 40)
if(ZERMELO_SANITIZE)
  set(soak_seconds 20)
endif()
add_test(NAME soak_short
  COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/soak/soak.py
    --server $<TARGET_FILE:zermelo-server> --proto ${PROJECT_SOURCE_DIR}/proto
    --out ${CMAKE_CURRENT_BINARY_DIR}/soak --forecast-dir ${PROJECT_SOURCE_DIR}/../shared/data/ocean
    --seconds ${soak_seconds})
set_tests_properties(soak_short PROPERTIES TIMEOUT 900 COST 1000)
# Under the sanitizers: 20 s, coarser and sparser graphs, longer hang guards (tests/soak/soak.py);
# each client makes every kind of call once however long that takes, so no verdict depends on
# the machine's speed.
if(ZERMELO_SANITIZE)
  set_tests_properties(soak_short PROPERTIES ENVIRONMENT ZERMELO_SANITIZE=1)
endif()
# Three zermelo-server replicas behind one `zermelo --server A,B,C` (round_robin, retries):
# calls spread over all three, and a replica stopped by SIGTERM mid-run fails no call
# (tests/soak/replicas.py). Under the sanitizers it runs fewer calls, with coarser plans.
add_test(NAME cli_three_replicas
  COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/soak/replicas.py
    $<TARGET_FILE:zermelo-server> $<TARGET_FILE:zermelo> ${CMAKE_CURRENT_BINARY_DIR}/replicas)
set_tests_properties(cli_three_replicas PROPERTIES TIMEOUT 600 COST 500)
if(ZERMELO_SANITIZE)
  set_tests_properties(cli_three_replicas PROPERTIES ENVIRONMENT ZERMELO_SANITIZE=1)
endif()
# Faults, one test each (tests/soak/faults.py says what each asserts). truncated_during_load and
# replaced_in_place change a file under loads that read it: core's LoadForecast parses a checked
# copy of the bytes (core/forecast/file_bytes.h), so netCDF-C and HDF5 never see them change.
set(fault_cases replaced deleted truncated_nc4 truncated_classic stalled_reader idle_connections
  cache_bound truncated_during_load replaced_in_place)
foreach(case IN LISTS fault_cases)
  add_test(NAME faults_${case}
    COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/soak/faults.py
      $<TARGET_FILE:zermelo-server> ${PROJECT_SOURCE_DIR}/proto ${CMAKE_CURRENT_BINARY_DIR}/faults
      ${PROJECT_SOURCE_DIR}/../shared/data/ocean ${case})
  set_tests_properties(faults_${case} PROPERTIES TIMEOUT 900 COST 500)
  if(ZERMELO_SANITIZE)
    set_tests_properties(faults_${case} PROPERTIES ENVIRONMENT ZERMELO_SANITIZE=1)
  endif()
endforeach()
# In the asan build (ZERMELO_SANITIZE=1) every case runs, sized for a Debug build 100 to 300 times
# slower than ci: coarser, sparser graphs with a looser tolerance, 300 s call guards (hang
# guards), health a 30 s guard, storms that end on counts of calls and on the fault having been
# seen, not on time alone, and stalled_reader with 6 stalled streams instead of 12.
