// zermelo-load-bench: the planning service under load, against core called directly.
//
// Not a test: it prints figures for a person to read (release build). Four parts:
//  1. core: PlanMission on the jet (P1, grid 0.4, smoothed) on T threads for S seconds;
//  2. server: C concurrent clients streaming the same plan through zermelo.v1.Planner over
//     loopback TCP for S seconds (an in-process server with T workers, or --server ADDR):
//     requests per second, p50/p99 latency, errors by code, and the overhead over (1). The
//     clients share the machine's cores with the server, so the throughput ratio charges the
//     server with their work too; with --server-pid (a zermelo-server process) the bench also
//     reads that process's CPU time, and compares CPU per plan in the server with core's;
//  3. OptimizeDeparture through the server (P1, window 0..15.7, step 0.25) with 1 and 2 workers,
//     best of 3 runs each;
//  4. how soon a cancelled and a deadline-expired plan free their worker.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <grpcpp/grpcpp.h>
#include <sys/resource.h>
#include <unistd.h>

#include "core/field/analytic_fields.h"
#include "core/mission/mission.h"
#include "server/request_conversion.h"
#include "tests/bench/bench_main.h"
#include "tests/server/service_fixture.h"

namespace zermelo::bench {
namespace {

using server::test::JetP1;

struct LoadFigures {
  int requests = 0;
  std::map<std::string, int> errors;
  std::vector<double> latencies_ms;
  double seconds = 0.0;
  double rps() const { return requests / seconds; }
  double Percentile(double p) {
    if (latencies_ms.empty()) return 0.0;
    std::sort(latencies_ms.begin(), latencies_ms.end());
    const auto k = static_cast<std::size_t>(p * static_cast<double>(latencies_ms.size() - 1));
    return latencies_ms[k];
  }
};

// Runs `one` on `threads` threads until `seconds` have passed; one() returns an error name or "".
template <typename One>
LoadFigures RunFor(int threads, double seconds, One one) {
  LoadFigures figures;
  std::mutex mutex;
  const auto start = Clock::now();
  const auto end =
      start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  std::vector<std::thread> workers;
  workers.reserve(static_cast<std::size_t>(threads));
  for (int t = 0; t < threads; ++t) {
    workers.emplace_back([&] {
      while (Clock::now() < end) {
        const auto begin = Clock::now();
        const std::string error = one();
        const double ms = std::chrono::duration<double, std::milli>(Clock::now() - begin).count();
        const std::lock_guard lock(mutex);
        if (error.empty()) {
          ++figures.requests;
          figures.latencies_ms.push_back(ms);
        } else {
          ++figures.errors[error];
        }
      }
    });
  }
  for (std::thread& w : workers) w.join();
  figures.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return figures;
}

void Print(const std::string& name, LoadFigures& f) {
  int errors = 0;
  for (const auto& [code, n] : f.errors) errors += n;
  std::cout << std::fixed << std::setprecision(1) << name << ": " << f.requests << " plans in "
            << f.seconds << " s = " << f.rps() << " per s, p50 " << f.Percentile(0.5) << " ms, p99 "
            << f.Percentile(0.99) << " ms, errors " << errors;
  for (const auto& [code, n] : f.errors) std::cout << " " << code << "=" << n;
  std::cout << "\n";
}

// CPU seconds (user + system) used so far by this process, or by process `pid` (from /proc).
double CpuSeconds(int pid) {
  if (pid == 0) {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
           1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  }
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  // Fields after the ")" closing the command name: state is field 3, utime 14, stime 15.
  std::istringstream rest(text.substr(text.rfind(')') + 2));
  std::string field;
  double ticks = 0.0;
  for (int k = 3; k <= 15 && rest >> field; ++k) {
    if (k >= 14) ticks += std::stod(field);
  }
  return ticks / static_cast<double>(sysconf(_SC_CLK_TCK));
}

// A server on loopback TCP with the service, its queue and cache.
class TcpServer {
 public:
  TcpServer(int threads, int queue_capacity)
      : queue_(threads, queue_capacity),
        cache_(std::size_t{1} << 30),
        service_(server::ServerConfig(), {}, &cache_, &queue_) {
    grpc::ServerBuilder builder;
    builder.AddListeningPort("127.0.0.1:0", grpc::InsecureServerCredentials(), &port_);
    builder.RegisterService(&service_);
    server_ = builder.BuildAndStart();
  }
  ~TcpServer() { server_->Shutdown(std::chrono::system_clock::now() + std::chrono::seconds(5)); }
  std::string address() const { return "127.0.0.1:" + std::to_string(port_); }
  server::WorkQueue& queue() { return queue_; }

 private:
  server::WorkQueue queue_;
  server::ForecastCache cache_;
  server::PlannerService service_;
  int port_ = 0;
  std::unique_ptr<grpc::Server> server_;
};

std::string PlanOnce(v1::Planner::Stub& stub, const v1::PlanMissionRequest& request) {
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(60));
  auto reader = stub.PlanMission(&context, request);
  v1::PlanMissionEvent event;
  bool reached = false;
  while (reader->Read(&event)) {
    if (event.has_result()) reached = event.result().outcome() == v1::OUTCOME_REACHED;
  }
  const grpc::Status status = reader->Finish();
  if (!status.ok()) return "code" + std::to_string(static_cast<int>(status.error_code()));
  return reached ? "" : "unreached";
}

double DepartureSeconds(int workers) {
  TcpServer server(workers, 4);
  auto stub = v1::Planner::NewStub(
      grpc::CreateChannel(server.address(), grpc::InsecureChannelCredentials()));
  v1::OptimizeDepartureRequest request;
  *request.mutable_mission() = JetP1();
  request.mutable_window()->mutable_begin()->set_field_time(0.0);
  request.mutable_window()->mutable_end()->set_field_time(15.7);
  request.mutable_window()->mutable_step()->set_field_time(0.25);
  grpc::ClientContext context;
  const auto start = Clock::now();
  auto reader = stub->OptimizeDeparture(&context, request);
  v1::OptimizeDepartureEvent event;
  double best = 0.0;
  while (reader->Read(&event)) {
    if (event.has_result()) best = event.result().best_depart().field_time();
  }
  const grpc::Status status = reader->Finish();
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  std::cout << "  departure with " << workers << " worker(s): " << std::setprecision(3) << seconds
            << " s, best t0 " << std::setprecision(4) << best
            << (status.ok() ? "" : " (" + status.error_message() + ")") << "\n";
  return seconds;
}

// Starts a heavy plan, stops it (cancel or a deadline) once it searches, and returns the ms from
// the stop to the worker being free.
double StopToFreeMs(bool cancel) {
  TcpServer server(1, 0);
  auto stub = v1::Planner::NewStub(
      grpc::CreateChannel(server.address(), grpc::InsecureChannelCredentials()));
  v1::PlanMissionRequest request;
  *request.mutable_mission() = JetP1();
  request.mutable_mission()->set_grid_spacing_m(0.02);
  request.mutable_mission()->set_method(v1::SEARCH_METHOD_TVE);
  grpc::ClientContext context;
  const auto deadline = std::chrono::system_clock::now() + std::chrono::milliseconds(800);
  if (!cancel) context.set_deadline(deadline);
  auto reader = stub->PlanMission(&context, request);
  v1::PlanMissionEvent event;
  while (reader->Read(&event)) {
    if (event.has_progress() && event.progress().stage() == v1::STAGE_SEARCHING) break;
  }
  Clock::time_point stopped = Clock::now();
  if (cancel) {
    context.TryCancel();
  } else {
    stopped +=
        std::chrono::duration_cast<Clock::duration>(deadline - std::chrono::system_clock::now());
  }
  while (reader->Read(&event)) {
  }
  (void)reader->Finish();
  server.queue().WaitIdle(Clock::now() + std::chrono::seconds(60));
  return std::chrono::duration<double, std::milli>(Clock::now() - stopped).count();
}

}  // namespace

int BenchMain(int argc, char** argv) {
  CLI::App app("zermelo-load-bench: the planning service under load (run a release build)");
  double seconds = 10.0;
  int clients = 8;
  int threads = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  std::string address;
  app.add_option("--seconds", seconds, "how long each load phase runs")->capture_default_str();
  app.add_option("--clients", clients, "concurrent clients")->capture_default_str();
  app.add_option("--threads", threads, "server workers and core threads")->capture_default_str();
  app.add_option("--server", address, "a running zermelo-server (default: one in-process)");
  int server_pid = 0;
  app.add_option("--server-pid", server_pid,
                 "that server's process id: compare its CPU time per plan with core's");
  CLI11_PARSE(app, argc, argv);

  v1::PlanMissionRequest request;
  *request.mutable_mission() = JetP1();
  server::BuiltinField jet{"jet", "", std::make_shared<core::MeanderingJet>()};
  server::ResolvedForecast resolved;
  resolved.id = "jet";
  resolved.builtin = &jet;
  core::Result<core::MissionRequest> mission =
      server::ToCoreMission(request.mission(), resolved, server::ServerConfig());
  if (!mission.ok()) {
    std::cerr << mission.status().ToString() << "\n";
    return 1;
  }
  std::cout << "jet P1, grid 0.4, smoothed; " << threads << " threads, " << clients << " clients, "
            << seconds << " s per phase\n";
  const double core_cpu_before = CpuSeconds(0);
  LoadFigures direct = RunFor(threads, seconds, [&]() -> std::string {
    core::Result<core::MissionResult> r = core::PlanMission(*mission);
    return r.ok() && r->outcome == core::MissionOutcome::kReached ? "" : "failed";
  });
  const double core_cpu_ms = 1e3 * (CpuSeconds(0) - core_cpu_before) / direct.requests;
  Print("core directly  ", direct);

  std::unique_ptr<TcpServer> own;
  if (address.empty()) {
    own = std::make_unique<TcpServer>(threads, clients);
    address = own->address();
  }
  auto channel = grpc::CreateChannel(address, grpc::InsecureChannelCredentials());
  auto stub = v1::Planner::NewStub(channel);
  const double server_cpu_before = CpuSeconds(server_pid);
  LoadFigures served = RunFor(clients, seconds, [&] { return PlanOnce(*stub, request); });
  const double server_cpu_s = CpuSeconds(server_pid) - server_cpu_before;
  Print("through server", served);
  std::cout << std::setprecision(1)
            << "server overhead: " << 100.0 * (direct.rps() / served.rps() - 1.0)
            << " % (throughput), "
            << 100.0 * (served.Percentile(0.5) / (direct.Percentile(0.5) * clients / threads) - 1.0)
            << " % (p50 latency against core's at the same load per worker)\n";
  if (server_pid != 0) {
    const double server_cpu_ms = 1e3 * server_cpu_s / served.requests;
    std::cout << std::setprecision(3) << "CPU per plan: core " << core_cpu_ms
              << " ms, server process " << server_cpu_ms << " ms: server overhead "
              << std::setprecision(1) << 100.0 * (server_cpu_ms / core_cpu_ms - 1.0) << " %\n";
  }
  own.reset();

  std::cout << "OptimizeDeparture through the server (P1, window 0..15.7, step 0.25):\n";
  double one = 1e9;
  double two = 1e9;
  for (int k = 0; k < 3; ++k) {
    one = std::min(one, DepartureSeconds(1));
    two = std::min(two, DepartureSeconds(2));
  }
  std::cout << std::setprecision(2) << "  speed-up 2 workers over 1 (best of 3 each): " << one / two
            << "x\n";

  std::vector<double> cancel_ms;
  std::vector<double> deadline_ms;
  for (int k = 0; k < 5; ++k) {
    cancel_ms.push_back(StopToFreeMs(true));
    deadline_ms.push_back(StopToFreeMs(false));
  }
  std::sort(cancel_ms.begin(), cancel_ms.end());
  std::sort(deadline_ms.begin(), deadline_ms.end());
  std::cout << std::setprecision(1) << "worker freed after a cancel: median " << cancel_ms[2]
            << " ms, max " << cancel_ms[4] << " ms; after a deadline: median " << deadline_ms[2]
            << " ms, max " << deadline_ms[4] << " ms (5 each)\n";
  return 0;
}

}  // namespace zermelo::bench
