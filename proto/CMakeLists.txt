# The API: generated code only, so no project warning flags (zermelo_warnings) here.
# zermelo_proto_messages is the messages alone (protobuf, no gRPC): what api/ and zermelo-plan
# link. zermelo_proto adds the gRPC services (the server and the client).
set(ZERMELO_PROTOS
  zermelo/v1/common.proto
  zermelo/v1/forecast.proto
  zermelo/v1/mission.proto
  zermelo/v1/planner.proto
  grpc/health/v1/health.proto)
add_library(zermelo_proto_messages STATIC ${ZERMELO_PROTOS})
add_library(zermelo::proto_messages ALIAS zermelo_proto_messages)
target_link_libraries(zermelo_proto_messages PUBLIC protobuf::libprotobuf)
target_include_directories(zermelo_proto_messages SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
protobuf_generate(TARGET zermelo_proto_messages IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR})

add_library(zermelo_proto STATIC)
add_library(zermelo::proto ALIAS zermelo_proto)
target_link_libraries(zermelo_proto PUBLIC zermelo_proto_messages gRPC::grpc++)
protobuf_generate(TARGET zermelo_proto LANGUAGE grpc PROTOS ${ZERMELO_PROTOS}
  GENERATE_EXTENSIONS .grpc.pb.h .grpc.pb.cc
  PLUGIN protoc-gen-grpc=$<TARGET_FILE:gRPC::grpc_cpp_plugin>
  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR})
