#include "core/forecast/load_forecast.h"

#include <type_traits>
#include <utility>

#include "core/forecast/curvilinear_reader.h"

namespace zermelo::core {

Result<ForecastGrid> LoadForecast(const std::string& path, const ReadOptions& options) {
  Result<ForecastData> regular = ReadForecast(path, options);
  if (regular.ok()) {
    return ForecastGrid(std::make_shared<const ForecastData>(std::move(regular).value()));
  }
  if (regular.status().code() != StatusCode::kFailedPrecondition) return regular.status();
  Result<CurvilinearForecastData> curvilinear = ReadCurvilinearForecast(path, options);
  if (!curvilinear.ok()) return curvilinear.status();
  return ForecastGrid(
      std::make_shared<const CurvilinearForecastData>(std::move(curvilinear).value()));
}

Result<ForecastGrid> AverageOverDiveBand(const ForecastGrid& grid, const DiveProfile& profile) {
  return std::visit(
      [&](const auto& data) -> Result<ForecastGrid> {
        using Data = std::decay_t<decltype(*data)>;
        Result<Data> averaged = AverageOverDiveBand(*data, profile);
        if (!averaged.ok()) return averaged.status();
        return ForecastGrid(std::make_shared<const Data>(std::move(averaged).value()));
      },
      grid);
}

const std::vector<double>& DepthLevels(const ForecastGrid& grid) {
  return std::visit([](const auto& data) -> const std::vector<double>& { return data->depth_m; },
                    grid);
}

const std::vector<double>& TimeSteps(const ForecastGrid& grid) {
  return std::visit(
      [](const auto& data) -> const std::vector<double>& { return data->time_unix_s; }, grid);
}

std::size_t BytesHeld(const ForecastGrid& grid) {
  return std::visit([](const auto& data) { return data->BytesHeld(); }, grid);
}

bool IsCurvilinear(const ForecastGrid& grid) {
  return std::holds_alternative<std::shared_ptr<const CurvilinearForecastData>>(grid);
}

}  // namespace zermelo::core
