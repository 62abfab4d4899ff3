#include "server/request_conversion.h"

namespace zermelo::server {

api::MissionForecast ToMissionForecast(const ResolvedForecast& forecast) {
  api::MissionForecast out;
  out.id = forecast.id;
  if (forecast.gridded) out.grid = &forecast.gridded->grid;
  if (forecast.builtin != nullptr) out.field = forecast.builtin->field;
  return out;
}

api::MissionLimits ToMissionLimits(const ServerConfig& config) {
  return {config.max_goals, config.max_grid_vertices, config.max_departure_samples};
}

core::Result<core::MissionRequest> ToCoreMission(const v1::MissionRequest& request,
                                                 const ResolvedForecast& forecast,
                                                 const ServerConfig& config) {
  return api::ToCoreMission(request, ToMissionForecast(forecast), ToMissionLimits(config));
}

core::Result<core::DepartureWindow> ToCoreWindow(const v1::DepartureWindow& window,
                                                 const ResolvedForecast& forecast,
                                                 const ServerConfig& config) {
  return api::ToCoreWindow(window, ToMissionForecast(forecast), ToMissionLimits(config));
}

}  // namespace zermelo::server
