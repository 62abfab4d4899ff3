cmake_minimum_required(VERSION 3.25)
project(zermelo VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

option(ZERMELO_WERROR "Treat compiler warnings as errors" OFF)
option(ZERMELO_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ZERMELO_BUILD_TESTS "Build the tests and benchmarks" ON)
# OFF leaves the benchmark programs (tests/bench) out of the default build, except the one a ctest
# runs; they can still be built by name. The asan preset sets it: nothing there runs them.
option(ZERMELO_BUILD_BENCHMARKS "Build the benchmark programs by default" ON)
# The libFuzzer targets of fuzz/ (clang only): everything compiles with libFuzzer's coverage
# (-fsanitize=fuzzer-no-link); see fuzz/CMakeLists.txt and scripts/fuzz.sh.
option(ZERMELO_FUZZ "Build the libFuzzer targets (clang)" OFF)

# Compiles go through ccache where it is installed (scripts/lib/ci_env.sh sets where its cache
# lives and how a clone in another folder hits it). It only saves time: the result is the same.
option(ZERMELO_CCACHE "Compile through ccache when it is installed" ON)
find_program(ZERMELO_CCACHE_PROGRAM ccache)
if(ZERMELO_CCACHE AND ZERMELO_CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${ZERMELO_CCACHE_PROGRAM})
endif()

# Warning flags for the project's own code; never linked into generated code.
add_library(zermelo_warnings INTERFACE)
target_compile_options(zermelo_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wold-style-cast -Wnon-virtual-dtor
  $<$<BOOL:${ZERMELO_WERROR}>:-Werror>)

if(ZERMELO_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(ZERMELO_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ZERMELO_FUZZ needs clang (libFuzzer): set CMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(spdlog REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(netCDF CONFIG REQUIRED)
# Debian's libgeographiclib-dev ships only a find module (no config file, no imported target).
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)
find_package(PROJ CONFIG REQUIRED)
# Debian ships no protobuf-config.cmake: the find module, then gRPC's own config.
find_package(Protobuf REQUIRED)
find_package(gRPC CONFIG REQUIRED)
# The server's /metrics (prometheus-cpp-dev: core, and pull's HTTP exposer on civetweb).
find_package(prometheus-cpp CONFIG REQUIRED)

# The version `--version` prints on all three binaries: project()'s, typed once above.
add_library(zermelo_version INTERFACE)
target_compile_definitions(zermelo_version INTERFACE ZERMELO_VERSION="${PROJECT_VERSION}")

add_subdirectory(core)
add_subdirectory(plan)
add_subdirectory(proto)
add_subdirectory(api)
add_subdirectory(mission_cli)
add_subdirectory(rpc)
add_subdirectory(server)
add_subdirectory(client)

if(ZERMELO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(deploy)
endif()
if(ZERMELO_FUZZ)
  enable_testing()
  add_subdirectory(fuzz)
endif()
