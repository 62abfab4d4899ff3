find_package(GTest REQUIRED)
include(GoogleTest)

# Unit and oracle tests of the core library. Each *_test.cc listed here is one suite.
add_executable(core_test
  core/analytic_fields_test.cc
  core/edge_cost_test.cc
  core/grid_graph_test.cc
  core/search_reference_test.cc
  core/search_test.cc
  core/status_test.cc
  core/zermelo_shooting_test.cc
)
target_link_libraries(core_test PRIVATE zermelo::core Boost::headers GTest::gtest_main GTest::gmock zermelo_warnings)
gtest_discover_tests(core_test DISCOVERY_TIMEOUT 60)

# Core must stay free of gRPC and protobuf (DESIGN.md): grep its sources for their headers.
add_test(NAME core_has_no_grpc
  COMMAND sh -c "! grep -rEn '#include *[<\"](grpc|grpcpp|google/protobuf)' '${PROJECT_SOURCE_DIR}/core'")

add_subdirectory(bench)
add_subdirectory(plan)
