#include "core/forecast/load_forecast.h"

#include <type_traits>
#include <utility>

#include "core/forecast/curvilinear_reader.h"
#include "core/forecast/file_identity.h"

namespace zermelo::core {

namespace {

// The regular reader first; the curvilinear one when the file says it is curvilinear.
template <typename ReadRegular, typename ReadCurvilinear>
Result<ForecastGrid> LoadEither(const ReadRegular& read_regular,
                                const ReadCurvilinear& read_curvilinear) {
  Result<ForecastData> regular = read_regular();
  if (regular.ok()) {
    return ForecastGrid(std::make_shared<const ForecastData>(std::move(regular).value()));
  }
  if (regular.status().code() != StatusCode::kFailedPrecondition) return regular.status();
  Result<CurvilinearForecastData> curvilinear = read_curvilinear();
  if (!curvilinear.ok()) return curvilinear.status();
  return ForecastGrid(
      std::make_shared<const CurvilinearForecastData>(std::move(curvilinear).value()));
}

}  // namespace

Result<ForecastGrid> LoadForecast(const std::string& path, const ReadOptions& options) {
  // The file must be the same before the first open and after the last read: both readers may
  // open it, and what a writer changes in between would be read as zeros or a mix.
  const WatchedFile watched(path);
  Result<ForecastGrid> grid = LoadEither([&] { return ReadForecast(path, options); },
                                         [&] { return ReadCurvilinearForecast(path, options); });
  const std::string& name = options.source_name.empty() ? path : options.source_name;
  if (Status s = watched.CheckUnchanged(name); !s.ok()) return s;
  return grid;
}

Result<ForecastGrid> LoadForecastFromMemory(const std::string& name, std::string_view bytes,
                                            const ReadOptions& options) {
  return LoadEither([&] { return ReadForecastFromMemory(name, bytes, options); },
                    [&] { return ReadCurvilinearForecastFromMemory(name, bytes, options); });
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
