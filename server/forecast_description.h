// v1::Forecast descriptions of what the server holds or can load.
#pragma once

#include "server/forecast_cache.h"
#include "server/forecast_catalog.h"
#include "server/resolved_forecast.h"
#include "zermelo/v1/forecast.pb.h"

namespace zermelo::server {

// A loaded gridded forecast: its extent, time span, levels, variables and bytes.
void DescribeLoaded(const CachedForecast& forecast, v1::Forecast* out);
// A built-in analytic field: its frame's box as the area, time unbounded.
void DescribeBuiltin(const BuiltinField& builtin, v1::Forecast* out);
// A file of the forecast directory not loaded yet: id and file only.
void DescribeLoadable(const CatalogEntry& entry, v1::Forecast* out);

}  // namespace zermelo::server
