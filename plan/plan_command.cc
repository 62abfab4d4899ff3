#include "plan/plan_command.h"

#include <chrono>
#include <exception>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include <CLI/CLI.hpp>

#include "api/result_conversion.h"
#include "client/client_flags.h"
#include "client/json_output.h"
#include "client/output_files.h"
#include "client/parse_errors.h"
#include "client/plan_table.h"
#include "client/progress_bar.h"
#include "client/shown_text.h"
#include "core/common/stop_condition.h"
#include "mission_cli/mission_flags.h"
#include "mission_cli/usage_error.h"
#include "plan/exit_codes.h"
#include "plan/local_planner.h"

namespace zermelo::plan {
namespace {

namespace v1 = zermelo::v1;
using mission_cli::FieldKind;

struct CommandLine {
  client::CommonFlags common;  // --output, --json, --quiet (the client's)
  mission_cli::PlanFlags plan;
  mission_cli::DepartureFlags departure;
  std::string timeout;
};

struct Io {
  std::istream& in;
  std::ostream& out;
  std::ostream& err;
  bool err_is_terminal;
};

// Prints "zermelo-plan: <message>" as exactly one line, escaped as the client escapes.
void PrintError(std::ostream& err, std::string_view message) {
  err << "zermelo-plan: " << client::Shown(std::string(message)) << '\n';
}

std::string DocumentFlag(const client::CommonFlags& common) {
  if (common.csv) return "--output csv";
  if (common.json) return common.output.empty() ? "--json" : "--output json";
  return "";
}

// Reports the mission's progress (and a departure search's samples) on the bar; PlanMission calls
// it from the pool's threads.
class ProgressReport {
 public:
  ProgressReport(client::ProgressBar* bar, const v1::OptimizeDepartureRequest* departure)
      : bar_(bar), departure_(departure), started_(std::chrono::steady_clock::now()) {}

  core::MissionProgressCallback Callback() {
    return [this](const core::MissionProgress& p) {
      const std::lock_guard lock(mutex_);
      if (departure_ != nullptr && p.departure) {
        v1::DepartureSample sample;
        api::ToProtoSample(p.departure->sample, departure_->mission().start().has_frame(),
                           p.departure->stage == core::DepartureStage::kRefining, &sample);
        bar_->PrintLine(client::FormatDepartureSample(sample, *departure_));
      }
      v1::Progress progress;
      api::ToProtoProgress(p, &progress);
      const auto elapsed = std::chrono::steady_clock::now() - started_;
      const auto seconds = std::chrono::duration_cast<std::chrono::seconds>(elapsed);
      progress.mutable_elapsed()->set_seconds(seconds.count());
      progress.mutable_elapsed()->set_nanos(static_cast<int>(
          std::chrono::duration_cast<std::chrono::nanoseconds>(elapsed - seconds).count()));
      bar_->Update(progress);
    };
  }

 private:
  client::ProgressBar* bar_;
  const v1::OptimizeDepartureRequest* departure_;
  std::chrono::steady_clock::time_point started_;
  std::mutex mutex_;
};

// Writes the files and prints the plan as `zermelo plan` does; the exit code follows the outcome.
int Finish(const CommandLine& cli, const v1::PlanResult& plan_result,
           const google::protobuf::Message& whole, const std::string& text, const Io& io) {
  std::vector<std::string> written;
  const int code = Code(ExitCodeFor(plan_result.outcome()));
  // An approximate plan is flyable: its files are written as a reached one's are.
  if (code == kExitReached || code == kExitApproximate) {
    written = client::WriteExports(plan_result, cli.plan.outputs, io.out);
  }
  if (cli.common.json) {
    io.out << client::PlanJson(whole, plan_result, written).dump(2, ' ', /*ensure_ascii=*/true)
           << '\n';
  } else if (cli.common.csv) {
    io.out << client::FormatWaypointTable(plan_result.plan(), client::TableForm::kCsv);
    for (const std::string& path : written) io.err << "wrote " << client::Shown(path) << '\n';
  } else {
    // With an output on standard output ("-o -"), the plan is for the pilot: on stderr.
    std::ostream& shown = client::WritesStandardOutput(cli.plan.outputs) ? io.err : io.out;
    shown << text;
    for (const std::string& path : written) shown << "wrote " << client::Shown(path) << '\n';
  }
  return code;
}

// The mission (and window) the flags describe; UsageError naming the flag.
v1::OptimizeDepartureRequest BuildRequest(const CommandLine& cli, std::istream& in) {
  client::CheckStandardOutput(cli.plan.outputs, DocumentFlag(cli.common));
  (void)client::ParseTimeout(cli.timeout, std::nullopt);
  const std::optional<v1::GotoText> goals = mission_cli::ReadGoalsFile(cli.plan.goals_file, in);
  if (cli.plan.forecast.empty()) throw mission_cli::UsageError(mission_cli::kForecastMissing);
  const FieldKind kind = cli.plan.forecast == "jet" ? FieldKind::kAnalytic : FieldKind::kGridded;
  v1::OptimizeDepartureRequest request;
  *request.mutable_mission() = mission_cli::BuildMissionRequest(cli.plan, kind, goals);
  if (!cli.departure.window.empty()) {
    *request.mutable_window() = mission_cli::BuildDepartureWindow(cli.departure, kind);
  }
  return request;
}

int Run(const CommandLine& cli, const Io& io) {
  const v1::OptimizeDepartureRequest request = BuildRequest(cli, io.in);
  const std::optional<double> timeout_s = client::ParseTimeout(cli.timeout, std::nullopt);
  const bool departure = request.has_window();

  const core::Result<LocalForecast> forecast = OpenLocalForecast(cli.plan.forecast, "--forecast");
  if (!forecast.ok()) {
    PrintError(io.err, forecast.status().message());
    return forecast.status().code() == core::StatusCode::kInternal ? kExitError : kExitBadArguments;
  }
  const core::StopCondition stop =
      timeout_s ? core::StopCondition::WithDeadline(
                      std::chrono::steady_clock::now() +
                      std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                          std::chrono::duration<double>(*timeout_s)))
                : core::StopCondition();
  client::ProgressBar bar(io.err, io.err_is_terminal, !cli.common.quiet && !cli.common.json);
  ProgressReport report(&bar, departure ? &request : nullptr);
  v1::DepartureResult departure_result;
  core::Result<v1::PlanResult> result =
      PlanLocally(request.mission(), *forecast, departure ? &request.window() : nullptr, stop,
                  report.Callback(), departure ? &departure_result : nullptr);
  if (result.ok()) {
    bar.Complete(result->plan().stats().termination_stage(),
                 result->outcome() == v1::OUTCOME_APPROXIMATE);
  }
  bar.Finish();
  if (!result.ok()) {
    PrintError(io.err, result.status().message());
    return Code(ExitCodeFor(result.status()));
  }
  if (!departure) return Finish(cli, *result, *result, client::FormatPlanResult(*result), io);
  *departure_result.mutable_plan() = *std::move(result);
  return Finish(cli, departure_result.plan(), departure_result,
                client::FormatDepartureResult(departure_result, request), io);
}

// The app with zermelo-plan's flags, writing into `cli`.
void AddFlags(CLI::App& app, CommandLine& cli) {
  app.footer(mission_cli::kExitCodesHelp);
  app.set_version_flag("--version", "zermelo-plan " ZERMELO_VERSION);
  mission_cli::AddPlanFlags(&app, &cli.plan);
  mission_cli::AddDepartureFlags(&app, &cli.departure, mission_cli::WindowFlag::kOptional);
  app.get_option("--forecast")
      ->description("a netCDF forecast file, or jet (DESIGN.md's analytic benchmark)")
      ->type_name("FILE|jet");
  app.add_option("--timeout", cli.timeout,
                 "stop planning after this long (\"90s\", \"10min\", \"1h\", or seconds); 0 = "
                 "never (default)")
      ->type_name("DURATION");
  client::AddOutputFlags(&app, &cli.common);
}

constexpr const char* kDescription =
    "zermelo-plan: the mission of `zermelo plan` (with --window, `zermelo departure`), planned "
    "in-process on a local forecast file or the analytic jet";

void Parse(CLI::App& app, const std::vector<std::string>& args) {
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 pops from the back
  app.parse(reversed);
}

constexpr std::string_view kPrefix = "zermelo-plan: ";

}  // namespace

PlanArguments ParsePlanArguments(const std::vector<std::string>& args, std::istream& in) {
  CLI::App app(kDescription, "zermelo-plan");
  CommandLine cli;
  AddFlags(app, cli);
  PlanArguments parsed;
  try {
    Parse(app, args);
    client::ResolveOutput(&cli.common);
    parsed.request = BuildRequest(cli, in);
  } catch (const CLI::ParseError& e) {
    parsed.error = e.get_exit_code() == 0 ? std::string("--help or --version: nothing to plan")
                                          : client::ParseErrorLine(app, e);
  } catch (const mission_cli::UsageError& e) {
    parsed.error = client::Shown(e.what());
  }
  if (parsed.error.starts_with(kPrefix)) parsed.error.erase(0, kPrefix.size());
  return parsed;
}

int RunPlanCommand(const std::vector<std::string>& args, std::istream& in, std::ostream& out,
                   std::ostream& err, bool err_is_terminal) {
  const Io io{in, out, err, err_is_terminal};
  CLI::App app(kDescription, "zermelo-plan");
  CommandLine cli;
  AddFlags(app, cli);
  try {
    Parse(app, args);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e, out, err);  // --help, --version
    err << client::ParseErrorLine(app, e) << '\n';
    return kExitBadArguments;
  }
  try {
    client::ResolveOutput(&cli.common);
    return Run(cli, io);
  } catch (const mission_cli::UsageError& e) {
    PrintError(err, e.what());
    return kExitBadArguments;
  } catch (const std::exception& e) {
    PrintError(err, e.what());
    return kExitError;
  }
}

}  // namespace zermelo::plan
