# zermelo_server_lib: the server's pieces (forecast catalog and cache, work queue, configuration,
# authentication, the service, and its side of api/'s conversions), linked by zermelo-server and server_test. Sources sorted, one
# per line.
add_library(zermelo_server_lib STATIC
  auth.cc
  compare_forecasts.cc
  error_details.cc
  connection_settings.cc
  forecast_cache.cc
  forecast_catalog.cc
  forecast_description.cc
  forecast_pages.cc
  health_listener.cc
  listen_failure.cc
  log_format.cc
  metrics.cc
  metrics_listener.cc
  planner_service.cc
  prometheus_metrics.cc
  request_conversion.cc
  request_id.cc
  server_config.cc
  signal_watcher.cc
  status_mapping.cc
  tls_files.cc
  unparsed_request_log.cc
  work_queue.cc
)
add_library(zermelo::server ALIAS zermelo_server_lib)
# OpenSSL (libssl-dev, which libgrpc-dev pulls in) reads the TLS files at start (tls_files.cc).
find_package(OpenSSL REQUIRED)
target_link_libraries(zermelo_server_lib
  PUBLIC zermelo::api zermelo::core zermelo::proto zermelo::rpc_status_proto gRPC::grpc++ CLI11::CLI11
    spdlog::spdlog prometheus-cpp::core
  PRIVATE zermelo::rpc zermelo_version zermelo_warnings OpenSSL::Crypto prometheus-cpp::pull nlohmann_json::nlohmann_json)

add_executable(zermelo-server main.cc)
target_link_libraries(zermelo-server PRIVATE zermelo_server_lib gRPC::grpc++_reflection zermelo_warnings)
# Its probe program is built beside it (core/CMakeLists.txt).
zermelo_probe_beside(zermelo-server)
