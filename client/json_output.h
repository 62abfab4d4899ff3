// --json: one JSON document on stdout per command, for scripts. Messages are converted with
// protobuf's JSON mapping keeping the .proto field names (snake_case, as documented there).
#pragma once

#include <string>
#include <vector>

#include <google/protobuf/message.h>
#include <nlohmann/json.hpp>

namespace zermelo::client {

// The message as JSON (proto field names, enums by name).
nlohmann::json MessageToJson(const google::protobuf::Message& message);

// {"result": <message>, "files_written": [paths]} for plan and departure.
nlohmann::json PlanJson(const google::protobuf::Message& result,
                        const std::vector<std::string>& files_written);

}  // namespace zermelo::client
