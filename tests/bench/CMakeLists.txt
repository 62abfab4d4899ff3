# zermelo-bench: figures of the search family on the meandering-jet benchmark of DESIGN.md. A
# program to run by hand (release build), not a test.
add_executable(zermelo-bench
  jet_bench.cc
  refly.cc
)
target_link_libraries(zermelo-bench PRIVATE
  zermelo::core CLI11::CLI11 nlohmann_json::nlohmann_json Boost::headers zermelo_warnings)
