# The flags, the plan's text, JSON and files and the one-line CLI11 errors, gRPC-free: zermelo-plan prints a
# plan with these as the client does.
add_library(zermelo_cli_text STATIC
  client_flags.cc
  cycle_text.cc
  enum_text.cc
  json_output.cc
  output_files.cc
  parse_errors.cc
  plan_table.cc
  progress_bar.cc
  text_table.cc)
add_library(zermelo::cli_text ALIAS zermelo_cli_text)
target_include_directories(zermelo_cli_text PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(zermelo_cli_text
  PUBLIC zermelo::mission_cli zermelo::proto_messages CLI11::CLI11 nlohmann_json::nlohmann_json
  PRIVATE zermelo::safe_text zermelo::format zermelo_warnings)

# The thin CLI over the gRPC stub. It depends on the API (zermelo_proto) and never on core/:
# the client_has_no_core ctest (tests/CMakeLists.txt) greps client/ for core includes. The
# exceptions are core/common/safe_text.h, whose small library (not core) escapes server text,
# and format.h, its own small library too. The mission flags are mission_cli's (zermelo-plan's too).
add_library(zermelo_client_lib STATIC
  channel.cc
  completion.cc
  commands.cc
  compare_table.cc
  exit_codes.cc
  forecast_text.cc
  keepalive.cc
  request_id.cc
  server_target.cc
  service_config.cc
  status_details.cc
  stream_retry.cc
  unreachable_status.cc)
add_library(zermelo::client_lib ALIAS zermelo_client_lib)
target_include_directories(zermelo_client_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(zermelo_client_lib
  PUBLIC zermelo::cli_text zermelo::mission_cli zermelo_proto zermelo::rpc_status_proto gRPC::grpc++
    CLI11::CLI11
    nlohmann_json::nlohmann_json
  PRIVATE zermelo::safe_text zermelo::format zermelo::rpc zermelo_version
    zermelo_warnings)

add_executable(zermelo main.cc)
target_link_libraries(zermelo PRIVATE zermelo_client_lib zermelo_warnings)
