# What every benchmark program shares (bench_main.h): main() itself, the build line, timing and
# median helpers, --repeat and --json, and the text tables.
add_library(zermelo_bench_main STATIC bench_main.cc text_table.cc)
target_link_libraries(zermelo_bench_main PUBLIC zermelo::core CLI11::CLI11 PRIVATE zermelo_warnings)
# One leg's search problem over a forecast file (forecast_setup.h), for the edge and corridor benches.
add_library(zermelo_bench_forecast_setup STATIC forecast_setup.cc flag_parsing.cc)
target_include_directories(zermelo_bench_forecast_setup PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(zermelo_bench_forecast_setup PUBLIC zermelo::core PRIVATE zermelo_warnings)

# zermelo-bench: figures of the search family on the meandering-jet benchmark of DESIGN.md. A
# program to run by hand (release build), not a test.
add_executable(zermelo-bench jet_bench.cc refly.cc)
target_link_libraries(zermelo-bench PRIVATE zermelo_bench_main
  zermelo::core CLI11::CLI11 nlohmann_json::nlohmann_json Boost::headers zermelo_warnings)

# zermelo-forecast-bench: load time, memory and ns per current model call on the real forecast
# files of ../shared/data/ocean, per interpolation scheme. Run by hand (release build); the ctest
# below only checks that a short run works and prints valid JSON naming all five files.
set(zermelo_ocean_data_dir "${PROJECT_SOURCE_DIR}/../shared/data/ocean")
add_executable(zermelo-forecast-bench forecast_bench.cc)
target_link_libraries(zermelo-forecast-bench PRIVATE zermelo_bench_main
  zermelo::core CLI11::CLI11 nlohmann_json::nlohmann_json Boost::headers zermelo_warnings)
target_link_libraries(zermelo-forecast-bench PRIVATE zermelo_test_paths)
zermelo_probe_beside(zermelo-forecast-bench)  # netCDF-4 loads need the probe program

add_test(NAME forecast_bench_json
  COMMAND ${CMAKE_COMMAND} -DBIN=$<TARGET_FILE:zermelo-forecast-bench>
    -DDATA_DIR=${zermelo_ocean_data_dir}
    -DFILES=wa_RTOFS_global.nc|dataset_french_coast.nc|WCOFS_subset.nc|Nordic_subset.nc|Arctic20_1to5Feb_2016.nc
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_forecast_bench.cmake)
set_tests_properties(forecast_bench_json PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED:" COST 1000)
# Unoptimised, building the 35 fields (each a GridLocator lattice of up to a million nodes) takes
# about 20 s apiece for the two large files, some 10 minutes in all: in a Debug build the test
# is listed but disabled (ctest reports it "Not Run"); it runs in 15-30 s in release and ci.
if(CMAKE_BUILD_TYPE STREQUAL "Debug")
  set_tests_properties(forecast_bench_json PROPERTIES DISABLED TRUE)
endif()

# zermelo-route-bench: smoothing and refinement of the ZA*TVE paths on the jet cases, against T*.
# Run by hand (release build).
add_executable(zermelo-route-bench route_bench.cc refly.cc)
target_link_libraries(zermelo-route-bench PRIVATE zermelo_bench_main
  zermelo::core CLI11::CLI11 nlohmann_json::nlohmann_json Boost::headers zermelo_warnings)

# zermelo-hard-bench: TVE, ZA*TVE and smoothing on the generated hard-case set of the jet
# (tests/support/jet_hard_cases.h), per case and in summary. Run by hand (release build).
add_executable(zermelo-hard-bench hard_bench.cc refly.cc)
target_link_libraries(zermelo-hard-bench PRIVATE zermelo_bench_main
  zermelo_jet_hard_cases CLI11::CLI11 Boost::headers zermelo_warnings)

# zermelo-refine-bench: the refinement against the optimal-control optimum T* on the jet's public
# and hard cases, its routes re-flown by refly.h. Run by hand (release or ci build).
add_executable(zermelo-refine-bench refine_bench.cc refly.cc)
target_link_libraries(zermelo-refine-bench PRIVATE zermelo_bench_main zermelo::core zermelo_jet_hard_cases
  CLI11::CLI11 nlohmann_json::nlohmann_json Boost::headers zermelo_warnings)

# zermelo-corridor-bench: the corridor search against the full fine search on the jet cases and
# one real forecast (skipped when ../shared/data/ocean is absent). Run by hand (release build).
add_executable(zermelo-corridor-bench corridor_bench.cc)
target_link_libraries(zermelo-corridor-bench PRIVATE zermelo_bench_main
  zermelo_bench_forecast_setup CLI11::CLI11 zermelo_warnings)
target_link_libraries(zermelo-corridor-bench PRIVATE zermelo_test_paths)

# zermelo-edge-bench: edge integration with and without steps on the forecast's breaks, on real
# forecast plans (skipped when ../shared/data/ocean is absent). Run by hand (release build).
add_executable(zermelo-edge-bench edge_bench.cc)
target_link_libraries(zermelo-edge-bench PRIVATE zermelo_bench_main
  zermelo_bench_forecast_setup CLI11::CLI11 zermelo_warnings)
target_link_libraries(zermelo-edge-bench PRIVATE zermelo_test_paths)

# zermelo-departure-bench: the optimal departure time on the jet (P1) against a brute-force scan,
# and its speed-up on 2 threads. Run by hand (release build).
add_executable(zermelo-departure-bench departure_bench.cc)
target_link_libraries(zermelo-departure-bench PRIVATE zermelo_bench_main
  zermelo::core CLI11::CLI11 nlohmann_json::nlohmann_json Boost::headers zermelo_warnings)

# zermelo-load-bench: the planning service under load against core called directly, the
# departure search through the server on 1 and 2 workers, and how soon a stopped plan frees its
# worker. Run by hand (release build).
add_executable(zermelo-load-bench server_load_bench.cc)
target_link_libraries(zermelo-load-bench PRIVATE zermelo_bench_main zermelo_server_lib CLI11::CLI11 zermelo_warnings)
target_link_libraries(zermelo-load-bench PRIVATE zermelo_test_paths)

# zermelo-cycle-bench: a forecast lookup with and without the file's version check (one stat),
# beside a plan through the same file, and the reference time's share of a load. Run by hand.
add_executable(zermelo-cycle-bench cycle_check_bench.cc)
target_link_libraries(zermelo-cycle-bench PRIVATE zermelo_bench_main zermelo_server_lib
  CLI11::CLI11 zermelo_test_paths zermelo_warnings)
zermelo_probe_beside(zermelo-cycle-bench)  # netCDF-4 loads need the probe program

# zermelo-metrics-bench: ns per recorded metrics event (Prometheus and the no-op) and one scrape's
# cost; scripts/metrics_overhead.sh measures the same in CPU per plan. Run by hand (release build).
add_executable(zermelo-metrics-bench metrics_bench.cc)
target_link_libraries(zermelo-metrics-bench PRIVATE zermelo_bench_main zermelo_server_lib CLI11::CLI11 zermelo_warnings)

# zermelo-read-bench: a forecast's load time through netCDF-C's file access and through memory
# (LoadForecast reads the bytes once and parses them with nc_open_mem), side by side on the real
# files. Run by hand (release or ci build).
add_executable(zermelo-read-bench read_bench.cc)
target_link_libraries(zermelo-read-bench PRIVATE zermelo_bench_main
  zermelo::core CLI11::CLI11 zermelo_warnings zermelo_test_paths)
zermelo_probe_beside(zermelo-read-bench)

# Without ZERMELO_BUILD_BENCHMARKS the programs above are built only when asked for by name, except
# zermelo-forecast-bench wherever its ctest (forecast_bench_json) runs.
if(NOT ZERMELO_BUILD_BENCHMARKS)
  set_target_properties(zermelo-bench zermelo-route-bench zermelo-hard-bench zermelo-refine-bench
    zermelo-corridor-bench
    zermelo-edge-bench zermelo-departure-bench zermelo-load-bench zermelo-metrics-bench
    zermelo-read-bench PROPERTIES EXCLUDE_FROM_ALL TRUE)
  get_test_property(forecast_bench_json DISABLED forecast_bench_disabled)
  if(forecast_bench_disabled)
    set_target_properties(zermelo-forecast-bench PROPERTIES EXCLUDE_FROM_ALL TRUE)
  endif()
endif()

# zermelo-compare-bench: the two Nordland models compared (in parallel, with the matrix) against
# their plans in turn, side by side. Run by hand (release or ci build).
add_executable(zermelo-compare-bench compare_bench.cc)
target_link_libraries(zermelo-compare-bench PRIVATE zermelo_bench_main zermelo::core
  CLI11::CLI11 zermelo_test_paths zermelo_warnings)

# zermelo-keep-out-bench: a plan through wa_RTOFS_global.nc with and without keep-out zones, side
# by side (time and its ratio). Run by hand (release or ci build).
add_executable(zermelo-keep-out-bench keep_out_bench.cc)
target_link_libraries(zermelo-keep-out-bench PRIVATE zermelo_bench_main zermelo::core
  CLI11::CLI11 zermelo_test_paths zermelo_warnings)
