#include "client/compare_table.h"

#include <algorithm>
#include <cstddef>

#include <grpcpp/support/status.h>

#include "client/enum_text.h"
#include "client/json_output.h"
#include "client/plan_table.h"
#include "client/shown_text.h"
#include "core/common/format.h"
#include "mission_cli/time_text.h"
#include "rpc/grpc_code_name.h"

namespace zermelo::client {
namespace {

namespace v1 = zermelo::v1;

bool HasRoute(const v1::ModelResult& model) {
  return model.code() == 0 && (model.result().outcome() == v1::OUTCOME_REACHED ||
                               model.result().outcome() == v1::OUTCOME_APPROXIMATE);
}

std::string CodeText(int code) {
  const std::string_view name = rpc::GrpcCodeName(static_cast<grpc::StatusCode>(code));
  return name.empty() ? "code " + std::to_string(code) : std::string(name);
}

std::string Cell(const v1::ReFlight& cell) {
  return FormatTime(cell.arrival()) + " (" + FormatSpan(cell.travel_time()) + ")";
}

double Seconds(const v1::TimeSpan& span) {
  return static_cast<double>(span.duration().seconds()) +
         static_cast<double>(span.duration().nanos()) * 1e-9;
}

}  // namespace

std::string FormatModelLine(const v1::ModelResult& model) {
  if (model.code() != 0) {
    return model.forecast_id() + ": " + CodeText(model.code()) + ": " + model.error();
  }
  const v1::PlanResult& result = model.result();
  std::string line = model.forecast_id() + ": " + OutcomeText(result.outcome());
  if (HasRoute(model)) {
    line += ", ETA " + FormatTime(result.plan().arrival()) + " (travel " +
            FormatSpan(result.plan().travel_time()) + ")";
  }
  if (!result.reason().empty()) line += ": " + result.reason();
  return line;
}

std::string FormatComparison(const std::vector<v1::ModelResult>& models,
                             const v1::CompareResult& result, TableForm form) {
  const int n = result.forecast_ids_size();
  if (form == TableForm::kCsv) {
    std::vector<std::vector<std::string>> rows;
    for (const v1::ReFlight& cell : result.matrix()) {
      const bool flies = cell.cannot_fly().empty();
      rows.push_back({result.forecast_ids(cell.route()), result.forecast_ids(cell.field()),
                      flies ? FormatTime(cell.arrival()) : "",
                      flies && cell.travel_time().has_duration()
                          ? core::FormatFixed(Seconds(cell.travel_time()), 3)
                          : "",
                      cell.cannot_fly()});
    }
    return FormatTable({"route", "field", "eta_utc", "travel_time_s", "cannot_fly"}, rows, {},
                       TableForm::kCsv);
  }
  std::vector<std::vector<std::string>> rows;
  for (const v1::ModelResult& model : models) {
    if (model.code() != 0) {
      rows.push_back({model.forecast_id(), CodeText(model.code()), "-", "-"});
      continue;
    }
    const bool route = HasRoute(model);
    rows.push_back({model.forecast_id(), OutcomeText(model.result().outcome()),
                    route ? FormatTime(model.result().plan().arrival()) : "-",
                    route ? FormatSpan(model.result().plan().travel_time()) : "-"});
  }
  std::string out = FormatTable({"model", "outcome", "ETA (UTC)", "travel time"}, rows);
  out += "\nEach model's route (rows) re-flown through each model's currents (columns):\n";
  std::vector<std::string> header{"route \\ currents"};
  for (int j = 0; j < n; ++j) header.push_back(result.forecast_ids(j));
  std::vector<std::string> notes;
  std::vector<std::vector<std::string>> matrix;
  for (int i = 0; i < n; ++i) {
    std::vector<std::string> row{result.forecast_ids(i)};
    for (int j = 0; j < n; ++j) {
      const int at = i * n + j;
      if (at >= result.matrix_size()) {
        row.emplace_back("-");
        continue;
      }
      const v1::ReFlight& cell = result.matrix(at);
      if (cell.cannot_fly().empty()) {
        row.push_back(Cell(cell));
      } else {
        // One note per reason: a failed model's row and column share theirs.
        auto note = std::find(notes.begin(), notes.end(), cell.cannot_fly());
        if (note == notes.end()) note = notes.insert(notes.end(), cell.cannot_fly());
        row.push_back("cannot fly [" + std::to_string(note - notes.begin() + 1) + "]");
      }
    }
    matrix.push_back(std::move(row));
  }
  out += FormatTable(header, matrix);
  for (std::size_t k = 0; k < notes.size(); ++k) {
    out += "[" + std::to_string(k + 1) + "] " + Shown(notes[k]) + "\n";
  }
  for (const std::string& left : result.not_covering()) {
    out += "not covering: " + Shown(left) + "\n";
  }
  return out;
}

nlohmann::json ComparisonJson(const std::vector<v1::ModelResult>& models,
                              const v1::CompareResult& result,
                              const std::vector<std::string>& files_written) {
  v1::CompareResult shown = result;
  shown.mutable_map()->clear_content();
  nlohmann::json document = {{"models", nlohmann::json::array()},
                             {"result", MessageToJson(shown)},
                             {"files_written", files_written},
                             {"eta_utc", nlohmann::json::object()},
                             {"matrix_travel_time_s", nlohmann::json::array()}};
  for (const v1::ModelResult& model : models) {
    document["models"].push_back(MessageToJson(model));
    const bool eta = HasRoute(model) && model.result().plan().arrival().has_utc();
    document["eta_utc"][model.forecast_id()] =
        eta ? nlohmann::json(mission_cli::FormatRfc3339(model.result().plan().arrival().utc()))
            : nlohmann::json(nullptr);
  }
  const int n = result.forecast_ids_size();
  for (int i = 0; i < n; ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (int j = 0; j < n && i * n + j < result.matrix_size(); ++j) {
      const v1::ReFlight& cell = result.matrix(i * n + j);
      row.push_back(cell.cannot_fly().empty() && cell.travel_time().has_duration()
                        ? nlohmann::json(Seconds(cell.travel_time()))
                        : nlohmann::json(nullptr));
    }
    document["matrix_travel_time_s"].push_back(std::move(row));
  }
  return document;
}

}  // namespace zermelo::client
