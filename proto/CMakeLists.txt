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

# google.rpc.Status and its error details (BadRequest, RetryInfo, ErrorInfo), which the server
# puts in every error's binary details and the client reads. Debian ships the protos in
# golang-github-gogo-googleapis-dev (plain proto3, no gogo imports); protoc runs here directly
# because protobuf_generate names its output after the source folder, which these are outside.
find_path(ZERMELO_GOOGLEAPIS_DIR google/rpc/error_details.proto
  PATHS /usr/share/gocode/src/github.com/gogo/googleapis NO_DEFAULT_PATH)
if(NOT EXISTS "${ZERMELO_GOOGLEAPIS_DIR}/google/rpc/status.proto" OR
   NOT EXISTS "${ZERMELO_GOOGLEAPIS_DIR}/google/rpc/error_details.proto")
  message(FATAL_ERROR "google/rpc/status.proto and error_details.proto not found (looked in "
    "'${ZERMELO_GOOGLEAPIS_DIR}'): install golang-github-gogo-googleapis-dev (scripts/setup.sh "
    "does), or set ZERMELO_GOOGLEAPIS_DIR to the folder that holds google/rpc/")
endif()
set(ZERMELO_RPC_STATUS_OUT ${CMAKE_CURRENT_BINARY_DIR}/google/rpc)
add_custom_command(
  OUTPUT ${ZERMELO_RPC_STATUS_OUT}/status.pb.h ${ZERMELO_RPC_STATUS_OUT}/status.pb.cc
         ${ZERMELO_RPC_STATUS_OUT}/error_details.pb.h ${ZERMELO_RPC_STATUS_OUT}/error_details.pb.cc
  COMMAND protobuf::protoc --cpp_out=${CMAKE_CURRENT_BINARY_DIR} -I${ZERMELO_GOOGLEAPIS_DIR}
          google/rpc/status.proto google/rpc/error_details.proto
  DEPENDS ${ZERMELO_GOOGLEAPIS_DIR}/google/rpc/status.proto
          ${ZERMELO_GOOGLEAPIS_DIR}/google/rpc/error_details.proto protobuf::protoc
  COMMENT "protoc: google/rpc/status.proto, error_details.proto" VERBATIM)
add_library(zermelo_rpc_status_proto STATIC
  ${ZERMELO_RPC_STATUS_OUT}/status.pb.cc ${ZERMELO_RPC_STATUS_OUT}/error_details.pb.cc)
add_library(zermelo::rpc_status_proto ALIAS zermelo_rpc_status_proto)
target_link_libraries(zermelo_rpc_status_proto PUBLIC protobuf::libprotobuf)
target_include_directories(zermelo_rpc_status_proto SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
