# zermelo_server_lib: the server's pieces (forecast catalog and cache, work queue, configuration,
# authentication, and the service), linked by zermelo-server and server_test. Sources sorted, one
# per line.
add_library(zermelo_server_lib STATIC
  auth.cc
  forecast_cache.cc
  forecast_catalog.cc
  server_config.cc
  work_queue.cc
)
add_library(zermelo::server ALIAS zermelo_server_lib)
target_link_libraries(zermelo_server_lib
  PUBLIC zermelo::core zermelo::proto gRPC::grpc++ CLI11::CLI11
  PRIVATE zermelo_warnings)
