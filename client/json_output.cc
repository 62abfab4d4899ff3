#include "client/json_output.h"

#include <stdexcept>

#include <google/protobuf/util/json_util.h>

#include "mission_cli/time_text.h"

namespace zermelo::client {

namespace v1 = zermelo::v1;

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

nlohmann::json PlanJson(const google::protobuf::Message& result, const v1::PlanResult& plan,
                        const std::vector<std::string>& files_written) {
  nlohmann::json document = {{"result", MessageToJson(result)},
                             {"files_written", files_written},
                             {"eta_utc", nullptr},
                             {"travel_time_s", nullptr},
                             {"forecast_reference_utc", nullptr}};
  const bool route =
      plan.outcome() == v1::OUTCOME_REACHED || plan.outcome() == v1::OUTCOME_APPROXIMATE;
  if (route && plan.plan().arrival().has_utc()) {
    document["eta_utc"] = mission_cli::FormatRfc3339(plan.plan().arrival().utc());
  }
  if (route && plan.plan().travel_time().has_duration()) {
    const google::protobuf::Duration& travel = plan.plan().travel_time().duration();
    document["travel_time_s"] =
        static_cast<double>(travel.seconds()) + static_cast<double>(travel.nanos()) * 1e-9;
  }
  // The spread's flat fields: the same null rules as eta_utc, and null without a spread.
  for (const char* key :
       {"eta_p10_utc", "eta_p50_utc", "eta_p90_utc", "travel_p10_s", "travel_p50_s", "travel_p90_s",
        "eta_spread_members", "eta_spread_finished", "eta_spread_cannot_fly_fraction"}) {
    document[key] = nullptr;
  }
  if (route && plan.has_eta_spread()) {
    const v1::EtaSpread& spread = plan.eta_spread();
    const auto utc = [&](const char* key, const v1::Time& time) {
      if (time.has_utc()) document[key] = mission_cli::FormatRfc3339(time.utc());
    };
    const auto seconds = [&](const char* key, const v1::TimeSpan& span) {
      if (span.has_duration()) document[key] = mission_cli::ToSeconds(span.duration());
    };
    utc("eta_p10_utc", spread.arrival_p10());
    utc("eta_p50_utc", spread.arrival_p50());
    utc("eta_p90_utc", spread.arrival_p90());
    seconds("travel_p10_s", spread.travel_p10());
    seconds("travel_p50_s", spread.travel_p50());
    seconds("travel_p90_s", spread.travel_p90());
    document["eta_spread_members"] = spread.members();
    document["eta_spread_finished"] = spread.finished();
    document["eta_spread_cannot_fly_fraction"] = spread.cannot_fly_fraction();
  }
  if (plan.plan().forecast_cycle().has_reference_time()) {
    document["forecast_reference_utc"] =
        mission_cli::FormatRfc3339(plan.plan().forecast_cycle().reference_time());
  }
  return document;
}

}  // namespace zermelo::client
