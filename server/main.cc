// zermelo-server: the planning service. Parses its configuration (flags, config file, ZERMELO_*
// environment), serves zermelo.v1.Planner with health checking and reflection (and, when asked,
// a plaintext health-only server and Prometheus /metrics), reports NOT_SERVING on both health
// services until the preload list is loaded, and on SIGTERM or SIGINT stops taking calls,
// gives running ones the grace period to finish, then cancels what is left. A second SIGTERM or
// SIGINT exits at once (128 + the signal); SIGHUP rescans the forecast directory; SIGUSR1,
// SIGUSR2 and SIGPIPE are ignored. Exit codes: 0 stopped, 1 preload failed, 2 bad configuration,
// 3 cannot listen. It needs zermelo-netcdf-probe beside it (or named by ZERMELO_NETCDF_PROBE).
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <grpcpp/ext/proto_server_reflection_plugin.h>
#include <grpcpp/grpcpp.h>
#include <grpcpp/health_check_service_interface.h>
#include <spdlog/cfg/env.h>
#include <spdlog/spdlog.h>

#include "core/forecast/metadata_probe.h"
#include "server/auth.h"
#include "server/connection_settings.h"
#include "server/forecast_cache.h"
#include "server/forecast_catalog.h"
#include "server/health_listener.h"
#include "server/listen_failure.h"
#include "server/log_format.h"
#include "server/message_limits.h"
#include "server/metrics_listener.h"
#include "server/planner_service.h"
#include "server/prometheus_metrics.h"
#include "server/server_config.h"
#include "server/signal_watcher.h"
#include "server/tls_files.h"
#include "server/unparsed_request_log.h"
#include "server/work_queue.h"

namespace zermelo::server {
namespace {

constexpr const char* kServiceName = "zermelo.v1.Planner";

// The host part of host:port with the port the server actually bound (for --listen HOST:0).
std::string BoundAddress(const std::string& listen, int port) {
  const auto colon = listen.rfind(':');
  return listen.substr(0, colon) + ":" + std::to_string(port);
}

int Preload(const ServerConfig& config, PlannerService& service) {
  for (const std::string& id : config.preload) {
    const auto started = std::chrono::steady_clock::now();
    core::Result<ResolvedForecast> forecast = service.Resolve(id, "preload");
    if (!forecast.ok()) {
      spdlog::critical("preload {}: {}", id, forecast.status().ToString());
      return 1;
    }
    spdlog::info("preloaded {} in {:.2f} s", id,
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
  }
  return 0;
}

// SIGHUP: the catalog reads the directory at every call, so a rescan is a listing for the log.
// Logs go to stderr, which has nothing to reopen.
void LogRescan(const ServerConfig& config, const ForecastCatalog& catalog) {
  if (!catalog.configured()) {
    spdlog::info("SIGHUP: no forecast directory to rescan; logging to stderr, nothing to reopen");
    return;
  }
  spdlog::info(
      "SIGHUP: forecast directory {} rescanned: {} forecast files (loaded forecasts stay "
      "until reloaded); logging to stderr, nothing to reopen",
      config.forecast_dir, catalog.List().size());
}

// --health-listen and --metrics-listen, when set: 0, or 3 (logged) when one cannot listen.
int StartSideListeners(const ServerConfig& config,
                       const std::shared_ptr<PrometheusMetrics>& metrics,
                       std::unique_ptr<HealthListener>& health,
                       std::unique_ptr<MetricsListener>& metrics_listener) {
  if (!config.health_listen.empty()) {
    core::Result<std::unique_ptr<HealthListener>> started =
        HealthListener::Start(config.health_listen);
    if (!started.ok()) {
      spdlog::critical("health-listen: {}", started.status().message());
      return 3;
    }
    health = std::move(*started);
    spdlog::info("health checks (plaintext, health only) on {}",
                 BoundAddress(config.health_listen, health->port()));
  }
  if (metrics) {
    core::Result<std::unique_ptr<MetricsListener>> started =
        MetricsListener::Start(config.metrics_listen, metrics);
    if (!started.ok()) {
      spdlog::critical("metrics-listen: {}", started.status().message());
      return 3;
    }
    metrics_listener = std::move(*started);
    spdlog::info("metrics on http://{}/metrics",
                 BoundAddress(config.metrics_listen, metrics_listener->port()));
  }
  return 0;
}

int Serve(const ServerConfig& config) {
  if (core::Status tls = CheckTlsFiles(config); !tls.ok()) {
    spdlog::critical("{}", tls.message());
    return 2;
  }
  core::Result<std::vector<std::string>> tokens =
      config.token_file.empty() ? std::vector<std::string>{} : ReadTokens(config.token_file);
  if (!tokens.ok()) {
    spdlog::critical("{}", tokens.status().message());
    return 2;
  }
  core::Result<std::shared_ptr<grpc::ServerCredentials>> credentials =
      BuildServerCredentials(config, *tokens);
  if (!credentials.ok()) {
    spdlog::critical("{}", credentials.status().message());
    return 2;
  }
  // At start, not at the first netCDF-4 load: an installation without the probe program must not
  // report SERVING and then refuse every netCDF-4 forecast.
  if (core::Result<std::string> probe = core::MetadataProbeProgram(); !probe.ok()) {
    spdlog::critical("{}", probe.status().message());
    return 2;
  }
  ForecastCatalog catalog;
  if (!config.forecast_dir.empty()) {
    core::Result<ForecastCatalog> scanned = ForecastCatalog::Scan(config.forecast_dir);
    if (!scanned.ok()) {
      spdlog::critical("{}", scanned.status().message());
      return 2;
    }
    catalog = std::move(*scanned);
    spdlog::info("forecast directory {}: {} files", config.forecast_dir, catalog.List().size());
  }

  // Before the queue, which runs jobs that record into it until the last one ends.
  const std::shared_ptr<PrometheusMetrics> metrics =
      config.metrics_listen.empty() ? nullptr : std::make_shared<PrometheusMetrics>();
  // Declared before the server: the queue must outlive Shutdown (its jobs finish the calls).
  WorkQueue queue(config.ResolvedPoolThreads(), config.queue_size);
  ForecastCache cache(config.cache_bytes);
  if (metrics) {
    cache.set_observer(metrics.get());
    metrics->SetGaugeSampler(ServerGauges(queue, cache));
  }
  PlannerService service(config, catalog, &cache, &queue,
                         metrics ? static_cast<Metrics*>(metrics.get()) : &NoMetrics());

  grpc::EnableDefaultHealthCheckService(true);
  grpc::reflection::InitProtoReflectionServerBuilderPlugin();
  grpc::ServerBuilder builder;
  int port = 0;
  // gRPC sets SO_REUSEPORT by default: a second server on a busy port would start and take part
  // of the first one's calls. Without it the bind fails.
  builder.AddChannelArgument(GRPC_ARG_ALLOW_REUSEPORT, 0);
  ApplyConnectionSettings(config.connection, config.max_deadline_s, &builder);
  builder.AddListeningPort(config.listen, *credentials, &port);
  builder.SetMaxSendMessageSize(static_cast<int>(kMaxSendMessageBytes));
  builder.RegisterService(&service);
  // Requests whose bytes do not parse never reach the service: logged and counted here.
  std::vector<std::unique_ptr<grpc::experimental::ServerInterceptorFactoryInterface>> interceptors;
  interceptors.push_back(std::make_unique<UnparsedRequestLogFactory>(
      metrics ? static_cast<Metrics*>(metrics.get()) : &NoMetrics()));
  builder.experimental().SetInterceptorCreators(std::move(interceptors));
  std::unique_ptr<grpc::Server> server = builder.BuildAndStart();
  if (!server || port == 0) {
    spdlog::critical("cannot listen on {}: {}", config.listen,
                     DescribeListenFailure(config.listen));
    return 3;
  }
  // The plaintext side listeners; declared after the queue and cache their figures read, so they
  // stop first.
  std::unique_ptr<HealthListener> health_listener;
  std::unique_ptr<MetricsListener> metrics_listener;
  if (int rc = StartSideListeners(config, metrics, health_listener, metrics_listener); rc != 0) {
    server->Shutdown(std::chrono::system_clock::now());
    return rc;
  }
  grpc::HealthCheckServiceInterface* health = server->GetHealthCheckService();
  health->SetServingStatus(false);
  const std::string bound = BoundAddress(config.listen, port);
  // The lines on stdout, the main one first: scripts and tests read the ports from them.
  std::cout << "zermelo-server listening on " << bound << std::endl;
  if (health_listener) {
    std::cout << "zermelo-server health listening on "
              << BoundAddress(config.health_listen, health_listener->port()) << std::endl;
  }
  if (metrics_listener) {
    std::cout << "zermelo-server metrics listening on "
              << BoundAddress(config.metrics_listen, metrics_listener->port()) << std::endl;
  }
  spdlog::info("listening on {} ({}), {} workers, queue {}, cache {} MB", bound,
               config.tls_cert.empty() ? "plaintext" : "TLS", queue.threads(),
               queue.queue_capacity(), config.cache_bytes >> 20);

  // From here signals are handled; one that came earlier is still pending and seen now.
  SignalWatcher signals([&] { LogRescan(config, catalog); });
  if (int rc = Preload(config, service); rc != 0) {
    server->Shutdown(std::chrono::system_clock::now());
    return rc;
  }
  health->SetServingStatus(kServiceName, true);
  health->SetServingStatus(true);
  if (health_listener) health_listener->SetServing(true);
  spdlog::info("serving");

  const int signal_number = signals.WaitForStop();
  spdlog::info("{}: shutting down, grace period {} s (a second one exits at once)",
               SignalName(signal_number), config.grace_period_s);
  health->SetServingStatus(false);
  if (health_listener) health_listener->SetServing(false);
  service.BeginShutdown();
  queue.StopAdmitting();
  const auto grace = std::chrono::duration_cast<std::chrono::system_clock::duration>(
      std::chrono::duration<double>(config.grace_period_s));
  // Waits for calls to finish; at the deadline gRPC cancels those left, which stops their work.
  server->Shutdown(std::chrono::system_clock::now() + grace);
  const bool drained = queue.WaitIdle(std::chrono::steady_clock::now() + std::chrono::seconds(5));
  spdlog::info("stopped ({})", drained ? "all work finished" : "work still running at exit");
  return 0;
}

}  // namespace
}  // namespace zermelo::server

int main(int argc, char** argv) {
  // Before any thread starts, so that every thread inherits the mask.
  zermelo::server::BlockServerSignals();

  // Prints --help's usage itself; an error is left to print here.
  const zermelo::server::ParsedConfig parsed = zermelo::server::ParseServerConfig(argc, argv);
  if (!parsed.config) {
    if (parsed.exit_code != 0) std::cerr << parsed.message << "\n";
    return parsed.exit_code;
  }
  // Validate() accepted the format, so it parses.
  spdlog::set_default_logger(zermelo::server::MakeStderrLogger(
      "zermelo-server", zermelo::server::ParseLogFormat(parsed.config->log_format)
                            .value_or(zermelo::server::LogFormat::kText)));
  spdlog::set_level(spdlog::level::from_str(parsed.config->log_level));
  spdlog::cfg::load_env_levels();
  zermelo::server::RouteGrpcLogsToSpdlog();
  return zermelo::server::Serve(*parsed.config);
}
