#include "client/json_output.h"

#include <stdexcept>

#include <google/protobuf/util/json_util.h>

namespace zermelo::client {

nlohmann::json MessageToJson(const google::protobuf::Message& message) {
  google::protobuf::util::JsonPrintOptions options;
  options.preserve_proto_field_names = true;
  std::string text;
  const auto status = google::protobuf::util::MessageToJsonString(message, &text, options);
  if (!status.ok()) {
    throw std::runtime_error("cannot convert " + message.GetTypeName() +
                             " to JSON: " + status.ToString());
  }
  return nlohmann::json::parse(text);
}

nlohmann::json PlanJson(const google::protobuf::Message& result,
                        const std::vector<std::string>& files_written) {
  return {{"result", MessageToJson(result)}, {"files_written", files_written}};
}

}  // namespace zermelo::client
