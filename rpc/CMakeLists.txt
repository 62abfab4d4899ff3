# Small gRPC-dependent helpers that the server and the CLI share. gRPC only: no core (the client
# must not link it) and no generated API code.
add_library(zermelo_rpc STATIC grpc_code_name.cc)
add_library(zermelo::rpc ALIAS zermelo_rpc)
target_include_directories(zermelo_rpc PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(zermelo_rpc PUBLIC gRPC::grpc++ PRIVATE zermelo_warnings)
