# zermelo_core: the planner as a pure C++ library. No gRPC or protobuf here (checked by the
# core_has_no_grpc test).
# safe_text has a library of its own: the CLI escapes the server's text with the same function,
# and client/ must not link core (client_has_no_core allows this one header).
add_library(zermelo_safe_text STATIC common/safe_text.cc)
add_library(zermelo::safe_text ALIAS zermelo_safe_text)
target_include_directories(zermelo_safe_text PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(zermelo_safe_text PRIVATE zermelo_warnings)
# format (numbers as text) likewise: the CLI and the benchmarks write numbers with it too.
add_library(zermelo_format STATIC common/format.cc)
add_library(zermelo::format ALIAS zermelo_format)
target_include_directories(zermelo_format PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(zermelo_format PRIVATE zermelo_warnings)
# Webb DDMM likewise (with the Status it returns): the CLI reads positions typed as pilots do.
add_library(zermelo_webb_ddmm STATIC common/status.cc formats/webb_ddmm.cc)
add_library(zermelo::webb_ddmm ALIAS zermelo_webb_ddmm)
target_include_directories(zermelo_webb_ddmm PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(zermelo_webb_ddmm PRIVATE zermelo::safe_text zermelo::format zermelo_warnings)

add_library(zermelo_core
  common/usable_cpus.cc
  compare/model_comparison.cc
  compare/route_reflight.cc
  common/termination.cc
  common/thread_pool.cc
  common/utc_time.cc
  control/trajectory_legs.cc
  control/zermelo_shooting.cc
  cost/edge_cost.cc
  departure/departure_search.cc
  departure/travel_time_curve.cc
  field/analytic_fields.cc
  field/axis_interpolation.cc
  field/grid_locator.cc
  field/gridded_field.cc
  field/velocity_records.cc
  field/land_obstacles.cc
  field/navigable_water.cc
  forecast/bathymetry.cc
  forecast/bathymetry_floor.cc
  forecast/cf_time.cc
  forecast/classic_extent.cc
  forecast/curvilinear_forecast_data.cc
  forecast/curvilinear_reader.cc
  forecast/decoded_size.cc
  forecast/dive_profile.cc
  forecast/file_bytes.cc
  forecast/file_identity.cc
  forecast/forecast_data.cc
  forecast/grid_axes.cc
  forecast/grid_projection.cc
  forecast/hdf5_errors.cc
  forecast/load_forecast.cc
  forecast/metadata_probe.cc
  forecast/metadata_walk.cc
  forecast/roms_vertical.cc
  forecast/sea_floor_variable.cc
  forecast/nc_file.cc
  forecast/netcdf_reader.cc
  forecast/reference_time.cc
  forecast/velocity_bound.cc
  forecast/velocity_variables.cc
  forecast/water_mask.cc
  formats/csv.cc
  formats/export_text.cc
  formats/geojson.cc
  formats/gpx.cc
  formats/kml.cc
  formats/seaglider_targets.cc
  formats/slocum_goto.cc
  formats/svg_map.cc
  formats/svg_text.cc
  geo/local_frame.cc
  graph/corridor_obstacles.cc
  graph/grid_graph.cc
  graph/obstacles.cc
  mission/mission.cc
  mission/mission_map.cc
  mission/mission_spread.cc
  mission/mission_world.cc
  mission/sample_currents.cc
  plan/plan_check.cc
  route/leg_flight.cc
  route/refinement.cc
  route/smoothing.cc
  search/corridor_search.cc
  search/search.cc
  search/zermelo_course.cc
  spread/arrival_summary.cc
  spread/error_model.cc
  spread/eta_spread.cc
  spread/homing.cc
  spread/member_errors.cc
  spread/perturbed_field.cc
  spread/random_modes.cc
  spread/spread_text.cc
  zones/keep_out_geojson.cc
  zones/zone_obstacles.cc
)
add_library(zermelo::core ALIAS zermelo_core)
# HDF5 itself (beside netCDF-C, which uses it): core/forecast/hdf5_errors.cc takes over its error
# reports on every loading thread.
# pkg-config rather than FindHDF5, which needs the C language enabled.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)
target_include_directories(zermelo_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(zermelo_core
  PUBLIC zermelo::safe_text zermelo::format zermelo::webb_ddmm Eigen3::Eigen Boost::headers
  PRIVATE zermelo_warnings nlohmann_json::nlohmann_json netCDF::netcdf PkgConfig::HDF5 PROJ::proj ${GeographicLib_LIBRARIES})

# zermelo-netcdf-probe (core/forecast/metadata_probe.h): the program that walks a netCDF-4 file's
# metadata under a CPU limit. Every program that loads forecasts looks for it beside itself:
# it is built beside zermelo-server, and zermelo_probe_beside() links it into another
# program's folder (the tests, zermelo-plan, the fuzz targets).
add_executable(zermelo-netcdf-probe forecast/netcdf_probe_main.cc forecast/chunk_index_check.cc)
target_link_libraries(zermelo-netcdf-probe
  PRIVATE zermelo_core netCDF::netcdf PkgConfig::HDF5 zermelo_warnings)
set_target_properties(zermelo-netcdf-probe PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/server)

# A symbolic link to the probe program in the calling folder's build directory (made once, at
# configure time, so it never goes stale), and each target builds the program first.
function(zermelo_probe_beside)
  set(link ${CMAKE_CURRENT_BINARY_DIR}/zermelo-netcdf-probe)
  if(NOT CMAKE_CURRENT_BINARY_DIR STREQUAL "${PROJECT_BINARY_DIR}/server")
    file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    file(CREATE_LINK ${PROJECT_BINARY_DIR}/server/zermelo-netcdf-probe ${link} SYMBOLIC)
  endif()
  foreach(target IN LISTS ARGN)
    add_dependencies(${target} zermelo-netcdf-probe)
  endforeach()
endfunction()
