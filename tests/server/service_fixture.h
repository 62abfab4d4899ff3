// An in-process PlannerService for tests: a WorkQueue, a ForecastCache and the service over the
// shared ocean files (when present), reached through the server's in-process channel.
#pragma once

#include <chrono>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <grpcpp/grpcpp.h>

#include "server/forecast_cache.h"
#include "server/forecast_catalog.h"
#include "server/message_limits.h"
#include "server/metrics.h"
#include "server/planner_service.h"
#include "server/server_config.h"
#include "server/work_queue.h"
#include "tests/support/test_paths.h"
#include "zermelo/v1/planner.grpc.pb.h"

namespace zermelo::server::test {

inline const std::string kOceanDir = test_paths::SharedDataDir() + "/ocean";

inline bool HaveOceanData() {
  return std::filesystem::exists(kOceanDir + "/wa_RTOFS_global.nc");
}

class InProcessServer {
 public:
  // `metrics` (its cache reads included) must outlive the server.
  explicit InProcessServer(ServerConfig config = DefaultConfig(), int threads = 2,
                           int queue_capacity = 4, Metrics* metrics = &NoMetrics())
      : config_(std::move(config)),
        queue_(threads, queue_capacity),
        cache_(config_.cache_bytes),
        service_(config_, Catalog(config_), &cache_, &queue_, metrics) {
    cache_.set_observer(metrics);
    grpc::ServerBuilder builder;
    builder.SetMaxSendMessageSize(static_cast<int>(kMaxSendMessageBytes));
    builder.RegisterService(&service_);
    server_ = builder.BuildAndStart();
    channel_ = server_->InProcessChannel(grpc::ChannelArguments());
    stub_ = v1::Planner::NewStub(channel_);
  }
  ~InProcessServer() {
    server_->Shutdown(std::chrono::system_clock::now() + std::chrono::seconds(5));
  }

  static ServerConfig DefaultConfig() {
    ServerConfig config;
    if (HaveOceanData()) config.forecast_dir = kOceanDir;
    config.cache_bytes = std::size_t{2} << 30;
    return config;
  }

  v1::Planner::Stub& stub() { return *stub_; }
  WorkQueue& queue() { return queue_; }
  ForecastCache& cache() { return cache_; }
  PlannerService& service() { return service_; }

 private:
  static ForecastCatalog Catalog(const ServerConfig& config) {
    if (config.forecast_dir.empty()) return {};
    core::Result<ForecastCatalog> catalog = ForecastCatalog::Scan(config.forecast_dir);
    return catalog.ok() ? std::move(*catalog) : ForecastCatalog();
  }

  ServerConfig config_;
  WorkQueue queue_;  // before the server: it must outlive Shutdown
  ForecastCache cache_;
  PlannerService service_;
  std::unique_ptr<grpc::Server> server_;
  std::shared_ptr<grpc::Channel> channel_;
  std::unique_ptr<v1::Planner::Stub> stub_;
};

// P1 of DESIGN.md's jet benchmark: (1.2, -2) to (8.8, 2) from t0 = 0 at V = 0.5, grid 0.4.
inline v1::MissionRequest JetP1() {
  v1::MissionRequest m;
  m.set_forecast_id("jet");
  m.mutable_start()->mutable_frame()->set_x(1.2);
  m.mutable_start()->mutable_frame()->set_y(-2.0);
  auto* goal = m.add_goals()->mutable_frame();
  goal->set_x(8.8);
  goal->set_y(2.0);
  m.mutable_depart()->set_field_time(0.0);
  m.set_speed_mps(0.5);
  m.set_grid_spacing_m(0.4);
  return m;
}

// Drains a PlanMission stream: every event, and the status.
struct PlanStream {
  std::vector<v1::PlanMissionEvent> events;
  grpc::Status status;
  const v1::PlanResult* result() const {
    return events.empty() || !events.back().has_result() ? nullptr : &events.back().result();
  }
};

inline PlanStream Plan(v1::Planner::Stub& stub, const v1::MissionRequest& mission,
                       std::chrono::milliseconds timeout = std::chrono::seconds(300)) {
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + timeout);
  v1::PlanMissionRequest request;
  *request.mutable_mission() = mission;
  PlanStream stream;
  auto reader = stub.PlanMission(&context, request);
  v1::PlanMissionEvent event;
  while (reader->Read(&event)) stream.events.push_back(event);
  stream.status = reader->Finish();
  return stream;
}

}  // namespace zermelo::server::test
