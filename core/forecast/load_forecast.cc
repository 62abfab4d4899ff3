#include "core/forecast/load_forecast.h"

#include <optional>
#include <type_traits>
#include <utility>

#include "core/common/status_macros.h"
#include "core/forecast/curvilinear_reader.h"
#include "core/forecast/file_bytes.h"
#include "core/forecast/read_guarded.h"

namespace zermelo::core {

namespace {

// The regular reader first; the curvilinear one when the file says it is curvilinear.
// `finish` completes the data (either kind) before it becomes immutable.
template <typename ReadRegular, typename ReadCurvilinear, typename Finish>
Result<ForecastGrid> LoadEither(const ReadRegular& read_regular,
                                const ReadCurvilinear& read_curvilinear, const Finish& finish) {
  Result<ForecastData> regular = read_regular();
  if (regular.ok()) {
    finish(*regular);
    return ForecastGrid(std::make_shared<const ForecastData>(std::move(regular).value()));
  }
  if (regular.status().code() != StatusCode::kFailedPrecondition) return regular.status();
  ASSIGN_OR_RETURN(CurvilinearForecastData curvilinear, read_curvilinear());
  finish(curvilinear);
  return ForecastGrid(std::make_shared<const CurvilinearForecastData>(std::move(curvilinear)));
}

Result<ForecastGrid> LoadAndFinish(const std::string& name, std::string_view bytes,
                                   const ReadOptions& options,
                                   const std::optional<FileIdentity>& identity) {
  return LoadEither([&] { return ReadForecastFromMemory(name, bytes, options); },
                    [&] { return ReadCurvilinearForecastFromMemory(name, bytes, options); },
                    [&](auto& data) { data.file = identity; });
}

}  // namespace

Result<ForecastGrid> LoadForecast(const std::string& path, const ReadOptions& options) {
  // Parsed from one checked copy of the bytes, never from the file: netCDF-C and HDF5 crash or
  // read zeros when a file changes under them, and both readers may open it. The copy is
  // released when the parse returns, so the peak is the file plus its decoded arrays.
  const std::string& name = options.source_name.empty() ? path : options.source_name;
  ASSIGN_OR_RETURN(FileBytes bytes,
                   ReadGuarded(name, [&] { return ReadFileBytes(path, name, options.max_bytes); }));
  return LoadAndFinish(name, bytes.view(), options, bytes.identity());
}

Result<ForecastGrid> LoadForecastFromMemory(const std::string& name, std::string_view bytes,
                                            const ReadOptions& options) {
  return LoadAndFinish(name, bytes, options, std::nullopt);
}

Result<ForecastGrid> AverageOverDiveBand(const ForecastGrid& grid, const DiveProfile& profile,
                                         std::span<const float> floor_depth_m) {
  return std::visit(
      [&](const auto& data) -> Result<ForecastGrid> {
        using Data = std::decay_t<decltype(*data)>;
        ASSIGN_OR_RETURN(Data averaged, AverageOverDiveBand(*data, profile, floor_depth_m));
        return ForecastGrid(std::make_shared<const Data>(std::move(averaged)));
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
