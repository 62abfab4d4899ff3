# zermelo_api: the mission's proto <-> core conversions (request_conversion, result_conversion),
# shared by the server and zermelo-plan. Protobuf messages and core only: never gRPC.
add_library(zermelo_api STATIC
  field_paths.cc
  request_conversion.cc
  result_conversion.cc
  spread_conversion.cc
)
add_library(zermelo::api ALIAS zermelo_api)
target_include_directories(zermelo_api PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(zermelo_api
  PUBLIC zermelo::core zermelo::proto_messages
  PRIVATE zermelo_warnings)
