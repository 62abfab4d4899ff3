#include "plan/local_planner.h"

#include <cstddef>
#include <filesystem>
#include <limits>
#include <utility>

#include "api/result_conversion.h"
#include "core/common/thread_pool.h"
#include "core/common/usable_cpus.h"
#include "core/field/analytic_fields.h"
#include "core/mission/mission_spread.h"

namespace zermelo::plan {

namespace v1 = zermelo::v1;

api::MissionForecast LocalForecast::View() const {
  api::MissionForecast view;
  view.id = id;
  if (grid) view.grid = &*grid;
  view.field = field;
  return view;
}

core::Result<LocalForecast> OpenLocalForecast(const std::string& id, const std::string& field) {
  LocalForecast forecast;
  forecast.id = id;
  if (id == "jet") {
    forecast.field = std::make_shared<core::MeanderingJet>();
    return forecast;
  }
  core::Result<core::ForecastGrid> grid = core::LoadForecast(id);
  if (!grid.ok()) return core::Status(grid.status().code(), field + ": " + grid.status().message());
  forecast.grid = std::move(*grid);
  // Named as the server's catalog names a file (its name without the extension), so that plans
  // and files name it alike.
  forecast.id = std::filesystem::path(id).stem().string();
  return forecast;
}

core::Result<v1::PlanResult> PlanLocally(const v1::MissionRequest& request,
                                         const LocalForecast& forecast,
                                         const v1::DepartureWindow* window,
                                         const core::StopCondition& stop,
                                         const core::MissionProgressCallback& progress,
                                         v1::DepartureResult* departure) {
  api::MissionForecast view = forecast.View();
  if (!request.bathymetry().empty() && !view.analytic()) {
    // A local path here, as --forecast is; named by its file name, as the server names it.
    const std::string& path = request.bathymetry();
    core::Result<core::Bathymetry> bathymetry =
        core::LoadBathymetry(path, std::filesystem::path(path).filename().string());
    if (!bathymetry.ok()) {
      return core::Status(bathymetry.status().code(),
                          "bathymetry: " + bathymetry.status().message());
    }
    view.bathymetry = std::make_shared<const core::Bathymetry>(std::move(bathymetry).value());
  }
  const api::MissionLimits limits;  // the server's defaults: a plan made here, it takes too
  core::Result<core::MissionRequest> mission = api::ToCoreMission(request, view, limits);
  if (!mission.ok()) return mission.status();
  std::optional<core::ThreadPool> pool;
  if (window != nullptr) {
    core::Result<core::DepartureWindow> w = api::ToCoreWindow(*window, view, limits);
    if (!w.ok()) return w.status();
    mission->departure_window = *w;
    mission->depart_time.reset();
  }
  if (window != nullptr || mission->eta_spread) {
    pool.emplace(core::UsableCpus());  // the container's CPU quota, not the host's cores
  }
  core::Result<core::MissionResult> result =
      core::PlanMission(*mission, pool ? &*pool : nullptr, progress, stop);
  if (!result.ok()) return result.status();
  if (core::Status s = core::AddEtaSpread(*mission, *result, pool ? &*pool : nullptr, stop);
      !s.ok()) {
    return s;
  }
  if (departure != nullptr && result->departure) {
    api::ToProtoDeparture(*result->departure, view.analytic(), departure);
  }
  v1::PlanResult out;
  // Files are written locally: no message bound applies.
  if (core::Status s = api::ToProtoResult(request, *result, view.analytic(), stop,
                                          std::numeric_limits<std::size_t>::max(), &out);
      !s.ok()) {
    return s;
  }
  return out;
}

}  // namespace zermelo::plan
