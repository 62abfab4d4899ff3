#include "client/commands.h"

#include <algorithm>
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <utility>

#include <CLI/CLI.hpp>
#include <grpcpp/grpcpp.h>

#include "client/channel.h"
#include "client/client_flags.h"
#include "client/compare_table.h"
#include "client/completion.h"
#include "client/cycle_text.h"
#include "client/exit_codes.h"
#include "client/forecast_text.h"
#include "client/json_output.h"
#include "client/output_files.h"
#include "client/parse_errors.h"
#include "client/plan_table.h"
#include "client/progress_bar.h"
#include "client/request_id.h"
#include "client/shown_text.h"
#include "client/stream_retry.h"
#include "client/text_table.h"
#include "grpc/health/v1/health.grpc.pb.h"
#include "zermelo/v1/planner.grpc.pb.h"

namespace zermelo::client {
namespace {

namespace v1 = zermelo::v1;
using grpc::health::v1::Health;
using grpc::health::v1::HealthCheckRequest;
using grpc::health::v1::HealthCheckResponse;

constexpr double kListTimeoutS = 30.0;
constexpr int kListPageSize = 1000;  // the server's largest page
constexpr double kHealthTimeoutS = 10.0;

constexpr const char* kFooter = mission_cli::kExitCodesHelp;  // both CLIs end --help with it

// A call that ended with a non-OK status.
class RpcFailure : public std::runtime_error {
 public:
  RpcFailure(std::string call, grpc::Status status, std::string request_id)
      : std::runtime_error(call),
        call_(std::move(call)),
        status_(std::move(status)),
        request_id_(std::move(request_id)) {}
  const std::string& call() const { return call_; }
  const grpc::Status& status() const { return status_; }
  const std::string& request_id() const { return request_id_; }

 private:
  std::string call_;
  grpc::Status status_;
  std::string request_id_;
};

struct Io {
  std::istream& in;
  std::ostream& out;
  std::ostream& err;
  bool err_is_terminal;
};

class Session {
 public:
  explicit Session(const CommonFlags& flags)
      : flags_(flags),
        channel_(MakeChannel(flags)),
        token_(ReadToken(flags)),
        request_id_(ChooseRequestId(flags.request_id)),
        planner_(v1::Planner::NewStub(channel_)) {}

  void Prepare(grpc::ClientContext* context, std::optional<double> default_timeout_s) const {
    PrepareContext(context, token_, request_id_, ParseTimeout(flags_.timeout, default_timeout_s));
  }

  // The request id of the call made with `context` (which Prepare set up), once it is over.
  std::string RequestId(const grpc::ClientContext& context) const {
    return RequestIdOf(context, request_id_);
  }
  // The failure of the call made with `context`.
  RpcFailure Failure(const std::string& call, const grpc::ClientContext& context,
                     grpc::Status status) const {
    return {call, std::move(status), RequestId(context)};
  }

  // Every page of the list, in one response. `call` names the command in an error line ("plan
  // failed: ..."). A server whose pages do not end (a token seen before) is an error, not a hang.
  v1::ListForecastsResponse ListForecasts(const std::string& call) const {
    v1::ListForecastsResponse all;
    std::set<std::string> tokens;
    v1::ListForecastsRequest request;
    request.set_page_size(kListPageSize);
    do {
      grpc::ClientContext context;
      Prepare(&context, kListTimeoutS);
      v1::ListForecastsResponse page;
      const grpc::Status status = planner_->ListForecasts(&context, request, &page);
      if (!status.ok()) throw Failure(call, context, status);
      if (!page.next_page_token().empty() && !tokens.insert(page.next_page_token()).second) {
        throw Failure(call, context,
                      {grpc::StatusCode::INTERNAL,
                       "the server's forecast list does not end (a page token came twice)"});
      }
      all.mutable_forecasts()->MergeFrom(page.forecasts());
      all.set_cache_bytes_used(page.cache_bytes_used());
      all.set_cache_bytes_limit(page.cache_bytes_limit());
      request.set_page_token(page.next_page_token());
    } while (!request.page_token().empty());
    return all;
  }

  // The kind of forecast `id`; UsageError listing the ids if the server has none by that name.
  FieldKind KindOf(const std::string& call, const std::string& flag, const std::string& id) const {
    const v1::ListForecastsResponse list = ListForecasts(call);
    std::string ids;
    for (const v1::Forecast& forecast : list.forecasts()) {
      if (forecast.id() == id) {
        return forecast.kind() == v1::FORECAST_KIND_ANALYTIC ? FieldKind::kAnalytic
                                                             : FieldKind::kGridded;
      }
      ids += (ids.empty() ? "" : ", ") + forecast.id();
    }
    // RunZermelo's catch shows the message escaped.
    throw UsageError(flag + ": the server has no forecast '" + id +
                     "' (it has: " + (ids.empty() ? std::string("none") : ids) + ")");
  }

  v1::Planner::Stub& planner() const { return *planner_; }
  const std::shared_ptr<grpc::Channel>& channel() const { return channel_; }
  const CommonFlags& flags() const { return flags_; }

 private:
  CommonFlags flags_;
  std::shared_ptr<grpc::Channel> channel_;
  std::string token_;
  std::string request_id_;
  std::unique_ptr<v1::Planner::Stub> planner_;
};

// ensure_ascii: nlohmann escapes C0 controls itself, and with this every byte past ASCII too (C1
// controls such as U+009B, CSI to some terminals): the document is printable ASCII.
void PrintJson(const Io& io, const nlohmann::json& document) {
  io.out << document.dump(2, ' ', /*ensure_ascii=*/true) << '\n';
}

// The flag that asks for a document on stdout, if any.
std::string DocumentFlag(const CommonFlags& common) {
  if (common.csv) return "--output csv";
  if (common.json) return common.output.empty() ? "--json" : "--output json";
  return "";
}

TableForm FormOf(const CommonFlags& common) {
  return common.csv ? TableForm::kCsv : TableForm::kText;
}

int RunForecasts(const CommonFlags& common, const Io& io) {
  const Session session(common);
  const v1::ListForecastsResponse response = session.ListForecasts("forecasts");
  const double now = NowUnixSeconds();
  if (common.json) {
    nlohmann::json document = MessageToJson(response);
    AddCycleAges(document, now);
    PrintJson(io, document);
  } else {
    io.out << FormatForecastList(response, FormOf(common), now);
  }
  return 0;
}

int RunLoad(const CommonFlags& common, const std::string& id, bool reload, const Io& io) {
  if (common.csv) throw UsageError("--output: csv has no rows for load; use table or json");
  const Session session(common);
  v1::LoadForecastRequest request;
  request.set_id(id);
  request.set_reload(reload);
  grpc::ClientContext context;
  session.Prepare(&context, std::nullopt);
  v1::LoadForecastResponse response;
  const grpc::Status status = session.planner().LoadForecast(&context, request, &response);
  if (!status.ok()) throw session.Failure("load", context, status);
  if (common.json) {
    PrintJson(io, MessageToJson(response));
  } else {
    io.out << FormatLoadResult(response);
  }
  return 0;
}

// Writes the files and prints the plan; the exit code follows the outcome.
int FinishPlan(const CommonFlags& common, const PlanFlags& plan_flags,
               const v1::PlanResult& plan_result, const google::protobuf::Message& whole,
               const std::string& text, const Io& io) {
  std::vector<std::string> written;
  const ExitCode code = ExitCodeFor(plan_result.outcome());
  // An approximate plan is flyable: its files are written as a reached one's are.
  if (code == ExitCode::kOk || code == ExitCode::kApproximate) {
    written = WriteExports(plan_result, plan_flags.outputs, io.out);
  }
  if (common.json) {
    PrintJson(io, PlanJson(whole, plan_result, written));
  } else if (common.csv) {
    io.out << FormatWaypointTable(plan_result.plan(), TableForm::kCsv);
    for (const std::string& path : written) io.err << "wrote " << Shown(path) << '\n';
  } else {
    // With an output on standard output ("-o -"), the plan is for the pilot: on stderr.
    std::ostream& shown = WritesStandardOutput(plan_flags.outputs) ? io.err : io.out;
    shown << text;
    for (const std::string& path : written) shown << "wrote " << Shown(path) << '\n';
  }
  return static_cast<int>(code);
}

int RunPlan(const CommonFlags& common, const PlanFlags& plan_flags, const Io& io) {
  // Everything the client can check, before any call.
  CheckStandardOutput(plan_flags.outputs, DocumentFlag(common));
  const std::optional<v1::GotoText> goals = ReadGoalsFile(plan_flags.goals_file, io.in);
  (void)BuildMissionRequest(plan_flags, FieldKind::kUnknown, goals);
  const Session session(common);
  const FieldKind kind = session.KindOf("plan", "--forecast", plan_flags.forecast);
  v1::PlanMissionRequest request;
  *request.mutable_mission() = BuildMissionRequest(plan_flags, kind, goals);

  ProgressBar bar(io.err, io.err_is_terminal, !common.quiet && !common.json);
  std::optional<v1::PlanResult> result;
  std::string request_id;  // the last attempt's
  const grpc::Status status = CallStreamRetryingOnce(
      "plan",
      [&] {
        grpc::ClientContext context;
        session.Prepare(&context, std::nullopt);
        std::unique_ptr<grpc::ClientReader<v1::PlanMissionEvent>> reader =
            session.planner().PlanMission(&context, request);
        v1::PlanMissionEvent event;
        bool got_message = false;
        while (reader->Read(&event)) {
          got_message = true;
          if (event.has_progress()) bar.Update(event.progress());
          if (event.has_result()) result = event.result();
        }
        grpc::Status finished = reader->Finish();
        request_id = session.RequestId(context);
        return StreamAttempt{std::move(finished), got_message};
      },
      io.err);
  if (result) {
    bar.Complete(result->plan().stats().termination_stage(),
                 result->outcome() == v1::OUTCOME_APPROXIMATE);
  }
  bar.Finish();
  if (!status.ok()) throw RpcFailure("plan", status, request_id);
  if (!result) {
    throw RpcFailure("plan", {grpc::StatusCode::INTERNAL, "the stream had no result"}, request_id);
  }
  return FinishPlan(common, plan_flags, *result, *result, FormatPlanResult(*result), io);
}

int RunDeparture(const CommonFlags& common, const PlanFlags& plan_flags,
                 const DepartureFlags& departure_flags, const Io& io) {
  CheckStandardOutput(plan_flags.outputs, DocumentFlag(common));
  const std::optional<v1::GotoText> goals = ReadGoalsFile(plan_flags.goals_file, io.in);
  (void)BuildMissionRequest(plan_flags, FieldKind::kUnknown, goals);
  (void)BuildDepartureWindow(departure_flags, FieldKind::kUnknown);
  const Session session(common);
  const FieldKind kind = session.KindOf("departure", "--forecast", plan_flags.forecast);
  v1::OptimizeDepartureRequest request;
  *request.mutable_mission() = BuildMissionRequest(plan_flags, kind, goals);
  *request.mutable_window() = BuildDepartureWindow(departure_flags, kind);

  ProgressBar bar(io.err, io.err_is_terminal, !common.quiet && !common.json);
  std::optional<v1::DepartureResult> result;
  std::string request_id;  // the last attempt's
  const grpc::Status status = CallStreamRetryingOnce(
      "departure",
      [&] {
        grpc::ClientContext context;
        session.Prepare(&context, std::nullopt);
        std::unique_ptr<grpc::ClientReader<v1::OptimizeDepartureEvent>> reader =
            session.planner().OptimizeDeparture(&context, request);
        v1::OptimizeDepartureEvent event;
        bool got_message = false;
        while (reader->Read(&event)) {
          got_message = true;
          if (event.has_progress()) bar.Update(event.progress());
          if (event.has_sample()) bar.PrintLine(FormatDepartureSample(event.sample(), request));
          if (event.has_result()) result = event.result();
        }
        grpc::Status finished = reader->Finish();
        request_id = session.RequestId(context);
        return StreamAttempt{std::move(finished), got_message};
      },
      io.err);
  if (result) {
    bar.Complete(result->plan().plan().stats().termination_stage(),
                 result->plan().outcome() == v1::OUTCOME_APPROXIMATE);
  }
  bar.Finish();
  if (!status.ok()) throw RpcFailure("departure", status, request_id);
  if (!result) {
    throw RpcFailure("departure", {grpc::StatusCode::INTERNAL, "the stream had no result"},
                     request_id);
  }
  return FinishPlan(common, plan_flags, result->plan(), *result,
                    FormatDepartureResult(*result, request), io);
}

// `zermelo compare`: the plan flags without --forecast and with --svg as the only file.
void AddCompareFlags(CLI::App* compare, PlanFlags* plan_flags, std::string* forecasts) {
  AddPlanFlags(compare, plan_flags);
  for (const char* name :
       {"--forecast", "--goto", "--geojson", "--kml", "--gpx", "--csv", "--targets"}) {
    compare->remove_option(compare->get_option(name));
  }
  compare->get_option("--svg")->description("write one map with every model's route overlaid");
  compare
      ->add_option("--forecasts", *forecasts,
                   "the forecasts to compare, ID,ID,... (default: every one covering the mission)")
      ->type_name("IDS");
}

int RunCompare(const CommonFlags& common, PlanFlags plan_flags, const std::string& forecasts,
               const Io& io) {
  CheckStandardOutput(plan_flags.outputs, DocumentFlag(common));
  if (plan_flags.depart.empty()) {
    throw UsageError("--depart: required by compare: the models are compared from one departure");
  }
  const std::vector<std::string> ids =
      forecasts.empty() ? std::vector<std::string>{} : mission_cli::SplitText(forecasts, ',');
  // The mission flags' errors name a forecast: the first one compared.
  plan_flags.forecast = ids.empty() ? std::string("(every covering forecast)") : ids.front();
  const std::optional<v1::GotoText> goals = ReadGoalsFile(plan_flags.goals_file, io.in);
  (void)BuildMissionRequest(plan_flags, FieldKind::kUnknown, goals);
  const Session session(common);
  const FieldKind kind =
      ids.empty() ? FieldKind::kGridded : session.KindOf("compare", "--forecasts", ids.front());
  v1::CompareForecastsRequest request;
  *request.mutable_mission() = BuildMissionRequest(plan_flags, kind, goals);
  request.mutable_mission()->clear_forecast_id();
  for (const std::string& id : ids) request.add_forecast_ids(id);

  ProgressBar bar(io.err, io.err_is_terminal, !common.quiet && !common.json);
  std::vector<v1::ModelResult> models;
  std::optional<v1::CompareResult> result;
  std::string request_id;
  const grpc::Status status = CallStreamRetryingOnce(
      "compare",
      [&] {
        grpc::ClientContext context;
        session.Prepare(&context, std::nullopt);
        std::unique_ptr<grpc::ClientReader<v1::CompareForecastsEvent>> reader =
            session.planner().CompareForecasts(&context, request);
        v1::CompareForecastsEvent event;
        bool got_message = false;
        models.clear();
        while (reader->Read(&event)) {
          got_message = true;
          if (event.has_progress()) bar.Update(event.progress());
          if (event.has_model()) {
            bar.PrintLine(FormatModelLine(event.model()));
            models.push_back(event.model());
          }
          if (event.has_result()) result = event.result();
        }
        grpc::Status finished = reader->Finish();
        request_id = session.RequestId(context);
        return StreamAttempt{std::move(finished), got_message};
      },
      io.err);
  bar.Finish();
  if (!status.ok()) throw RpcFailure("compare", status, request_id);
  if (!result) {
    throw RpcFailure("compare", {grpc::StatusCode::INTERNAL, "the stream had no result"},
                     request_id);
  }
  std::sort(models.begin(), models.end(), [](const v1::ModelResult& a, const v1::ModelResult& b) {
    return a.index() < b.index();
  });
  std::vector<std::string> written;
  if (!plan_flags.outputs.svg.empty()) {
    if (result->map().content().empty()) {
      io.err << "zermelo: compare: no model has a route: no map written\n";
    } else {
      v1::PlanResult files;
      *files.add_exports() = result->map();
      written = WriteExports(files, plan_flags.outputs, io.out);
    }
  }
  if (common.json) {
    PrintJson(io, ComparisonJson(models, *result, written));
  } else {
    std::ostream& shown = WritesStandardOutput(plan_flags.outputs) ? io.err : io.out;
    shown << FormatComparison(models, *result, FormOf(common));
    for (const std::string& path : written) io.err << "wrote " << Shown(path) << '\n';
  }
  const bool any_route = std::any_of(models.begin(), models.end(), [](const v1::ModelResult& m) {
    return m.code() == 0 && (m.result().outcome() == v1::OUTCOME_REACHED ||
                             m.result().outcome() == v1::OUTCOME_APPROXIMATE);
  });
  return static_cast<int>(any_route ? ExitCode::kOk : ExitCode::kUnreachable);
}

int RunSample(const CommonFlags& common, const SampleFlags& sample_flags, const Io& io) {
  (void)BuildSampleRequest(sample_flags, FieldKind::kUnknown);
  const Session session(common);
  const FieldKind kind = session.KindOf("sample", "--forecast", sample_flags.forecast);
  const v1::SampleCurrentsRequest request = BuildSampleRequest(sample_flags, kind);
  grpc::ClientContext context;
  session.Prepare(&context, kListTimeoutS);
  v1::SampleCurrentsResponse response;
  const grpc::Status status = session.planner().SampleCurrents(&context, request, &response);
  if (!status.ok()) throw session.Failure("sample", context, status);
  if (common.json) {
    PrintJson(io, MessageToJson(response));
  } else {
    io.out << FormatSamples(response, FormOf(common));
  }
  return 0;
}

int RunHealth(const CommonFlags& common, const std::string& service, const Io& io) {
  const Session session(common);
  std::unique_ptr<Health::Stub> health = Health::NewStub(session.channel());
  HealthCheckRequest request;
  request.set_service(service);
  grpc::ClientContext context;
  session.Prepare(&context, kHealthTimeoutS);
  HealthCheckResponse response;
  const grpc::Status status = health->Check(&context, request, &response);
  if (!status.ok()) throw session.Failure("health", context, status);
  if (common.json) {
    PrintJson(io, MessageToJson(response));
  } else {
    const std::string status_name = HealthCheckResponse::ServingStatus_Name(response.status());
    io.out << (common.csv ? FormatTable({"status"}, {{status_name}}, {}, TableForm::kCsv)
                          : status_name + "\n");
  }
  return static_cast<int>(
      response.status() == HealthCheckResponse::SERVING ? ExitCode::kOk : ExitCode::kUnreachable);
}

}  // namespace

int RunZermelo(const std::vector<std::string>& args, std::ostream& out, std::ostream& err,
               bool err_is_terminal) {
  return RunZermelo(args, std::cin, out, err, err_is_terminal);
}

int RunZermelo(const std::vector<std::string>& args, std::istream& in, std::ostream& out,
               std::ostream& err, bool err_is_terminal) {
  const Io io{in, out, err, err_is_terminal};
  CLI::App app{"zermelo: plans time-optimal glider routes on a Zermelo planning server.",
               "zermelo"};
  app.footer(kFooter);
  app.set_version_flag("--version", "zermelo " ZERMELO_VERSION);
  app.require_subcommand(1);

  CommonFlags common;
  PlanFlags plan_flags;
  DepartureFlags departure_flags;
  SampleFlags sample_flags;
  std::string load_id;
  bool reload = false;
  std::string service;

  CLI::App* forecasts = app.add_subcommand(
      "forecasts", "list the server's forecasts (area, time span, depths, memory) and cache use");
  CLI::App* load = app.add_subcommand("load", "load a forecast into the server's cache");
  load->add_option("ID", load_id, "the forecast's id or file name")->required();
  load->add_flag("--reload", reload, "read the file again even if it is loaded");
  CLI::App* plan = app.add_subcommand(
      "plan", "plan a route from --start through each goal; print the waypoints and ETA");
  CLI::App* departure = app.add_subcommand(
      "departure", "find the departure in --window that arrives soonest, and plan it");
  CLI::App* compare = app.add_subcommand(
      "compare",
      "plan one mission through several forecasts; print each model's ETA and each route "
      "re-flown through every other model");
  CLI::App* sample = app.add_subcommand(
      "sample", "print the forecast's current (east, north, speed) at points or a lattice");
  CLI::App* health =
      app.add_subcommand("health", "ask whether the server is serving (exit 0) or not (exit 4)");
  std::string shell;
  CLI::App* completion = app.add_subcommand(
      "completion", "print a shell completion script: source <(zermelo completion bash)");
  completion->add_option("SHELL", shell, "bash or zsh")->required();
  health->add_option("--service", service, "a service name (default: the whole server)")
      ->type_name("NAME");
  AddPlanFlags(plan, &plan_flags);
  AddPlanFlags(departure, &plan_flags);
  AddDepartureFlags(departure, &departure_flags);
  PlanFlags compare_flags;
  std::string compare_forecasts;
  AddCompareFlags(compare, &compare_flags, &compare_forecasts);
  AddSampleFlags(sample, &sample_flags);
  AddCommonFlags(&app, &common);  // before the command, as well as after it
  for (CLI::App* command : {forecasts, load, plan, departure, compare, sample, health}) {
    AddCommonFlags(command, &common);
    command->footer(kFooter);
  }

  std::vector<std::string> reversed(args.rbegin(), args.rend());
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& error) {
    if (error.get_exit_code() == 0) return app.exit(error, out, err);  // --help, --version
    err << ParseErrorLine(app, error) << '\n';
    return static_cast<int>(ExitCode::kBadInput);
  }

  try {
    if (completion->parsed()) {
      out << CompletionScript(app, shell);
      return 0;
    }
    ResolveOutput(&common);
    if (forecasts->parsed()) return RunForecasts(common, io);
    if (load->parsed()) return RunLoad(common, load_id, reload, io);
    if (plan->parsed()) return RunPlan(common, plan_flags, io);
    if (departure->parsed()) return RunDeparture(common, plan_flags, departure_flags, io);
    if (compare->parsed()) return RunCompare(common, compare_flags, compare_forecasts, io);
    if (sample->parsed()) return RunSample(common, sample_flags, io);
    if (health->parsed()) return RunHealth(common, service, io);
  } catch (const RpcFailure& failure) {
    err << FormatRpcError(failure.call(), failure.status(), common.server, failure.request_id())
        << '\n';
    return static_cast<int>(ExitCodeFor(failure.status().error_code()));
  } catch (const UsageError& error) {
    // Escaped here once: messages quote the server's ids and names, and the user's flags.
    err << "zermelo: " << Shown(error.what()) << '\n';
    return static_cast<int>(ExitCode::kBadInput);
  } catch (const std::exception& error) {
    err << "zermelo: " << Shown(error.what()) << '\n';
    return static_cast<int>(ExitCode::kOther);
  }
  err << "zermelo: no command given (see zermelo --help)\n";
  return static_cast<int>(ExitCode::kBadInput);
}

}  // namespace zermelo::client
