# libFuzzer targets, one per parser of outside input (README "Fuzzing"; scripts/fuzz.sh runs them).
# Built with ZERMELO_FUZZ=ON (clang only): the whole project then compiles with
# -fsanitize=fuzzer-no-link (coverage for libFuzzer) on top of the preset's sanitizers, and these
# executables link libFuzzer's main with -fsanitize=fuzzer. Each is also a ctest that replays its
# seed corpus (fuzz/corpus/NAME) and runs a fixed number of mutations from a fixed seed, so a
# verdict never depends on the machine's speed.
set(ZERMELO_FUZZ_RUNS 2000 CACHE STRING "Mutations each fuzz ctest runs (from -seed=1)")

# The netCDF target's run-time seeds besides its corpus: tests/data's CDL files as .nc.
find_program(NCGEN ncgen REQUIRED)
set(netcdf_seed_dir ${CMAKE_CURRENT_BINARY_DIR}/seeds/netcdf_forecast)
file(GLOB cdl_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/data/*.cdl)
set(netcdf_seeds)
foreach(cdl ${cdl_files})
  get_filename_component(name ${cdl} NAME_WE)
  add_custom_command(OUTPUT ${netcdf_seed_dir}/${name}.nc
    COMMAND ${CMAKE_COMMAND} -E make_directory ${netcdf_seed_dir}
    COMMAND ${NCGEN} -o ${netcdf_seed_dir}/${name}.nc ${cdl}
    DEPENDS ${cdl} VERBATIM)
  list(APPEND netcdf_seeds ${netcdf_seed_dir}/${name}.nc)
endforeach()
add_custom_target(zermelo_fuzz_netcdf_seeds ALL DEPENDS ${netcdf_seeds})

set(ZERMELO_FUZZ_TARGETS "" CACHE INTERNAL "")
function(zermelo_fuzz_target name)
  add_executable(${name}_fuzz ${name}_fuzz.cc)
  target_link_libraries(${name}_fuzz PRIVATE ${ARGN} zermelo_warnings)
  target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
  zermelo_probe_beside(${name}_fuzz)
  set(ZERMELO_FUZZ_TARGETS ${ZERMELO_FUZZ_TARGETS} ${name} CACHE INTERNAL "")
endfunction()

zermelo_fuzz_target(netcdf_forecast zermelo::core)
zermelo_fuzz_target(bathymetry zermelo::core)
zermelo_fuzz_target(goto_list zermelo::core)
zermelo_fuzz_target(webb_ddmm zermelo::core)
zermelo_fuzz_target(rfc3339 zermelo::core)
zermelo_fuzz_target(cf_time zermelo::core)
zermelo_fuzz_target(client_time_text zermelo::client_lib)
zermelo_fuzz_target(server_config zermelo::server)
zermelo_fuzz_target(request_conversion zermelo::server)
add_dependencies(netcdf_forecast_fuzz zermelo_fuzz_netcdf_seeds)
add_dependencies(bathymetry_fuzz zermelo_fuzz_netcdf_seeds)

foreach(name ${ZERMELO_FUZZ_TARGETS})
  set(seeds ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set(extra)
  set(runs ${ZERMELO_FUZZ_RUNS})
  if(name STREQUAL "netcdf_forecast" OR name STREQUAL "bathymetry")
    list(APPEND seeds ${netcdf_seed_dir})
    set(extra -max_len=65536)
  endif()
  # The slow ones (a netCDF-4 file through HDF5; CLI11 building its parser for every input).
  if(name STREQUAL "netcdf_forecast" OR name STREQUAL "bathymetry" OR name STREQUAL "server_config")
    math(EXPR runs "${ZERMELO_FUZZ_RUNS} / 8")
  endif()
  # -timeout=0: a slow machine must not fail the test; a hang still meets ctest's timeout.
  add_test(NAME fuzz_${name}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_target.sh --fresh $<TARGET_FILE:${name}_fuzz>
      ${CMAKE_CURRENT_BINARY_DIR}/ctest/${name} -seed=1 -runs=${runs} -timeout=0 ${extra}
      -- ${seeds})
endforeach()
