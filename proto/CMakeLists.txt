# The gRPC API: generated code only, so no project warning flags (zermelo_warnings) here.
add_library(zermelo_proto STATIC
  zermelo/v1/common.proto
  zermelo/v1/forecast.proto
  zermelo/v1/mission.proto
  zermelo/v1/planner.proto
  grpc/health/v1/health.proto)
add_library(zermelo::proto ALIAS zermelo_proto)
target_link_libraries(zermelo_proto PUBLIC protobuf::libprotobuf gRPC::grpc++)
target_include_directories(zermelo_proto SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
protobuf_generate(TARGET zermelo_proto IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR})
protobuf_generate(TARGET zermelo_proto LANGUAGE grpc
  GENERATE_EXTENSIONS .grpc.pb.h .grpc.pb.cc
  PLUGIN protoc-gen-grpc=$<TARGET_FILE:gRPC::grpc_cpp_plugin>
  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR})
