// ListForecasts' pages (Google's AIP-158): every forecast in id order and a page token naming the
// last id a page held, so that a load or an eviction between two pages neither repeats nor skips
// one. The token is that id in hex: opaque to clients, checked when it comes back.
#pragma once

#include <map>
#include <string>

#include "core/common/status.h"
#include "zermelo/v1/forecast.pb.h"

namespace zermelo::server {

inline constexpr int kDefaultForecastPageSize = 100;
inline constexpr int kMaxForecastPageSize = 1000;

// The token of a page whose last forecast is `last_id`.
std::string ForecastPageToken(const std::string& last_id);

// Fills `out` with the page of `all` (keyed by id) that `page_size` and `page_token` ask for, and
// its next_page_token. INVALID_ARGUMENT naming page_size or page_token for a negative size or a
// token this server did not issue.
core::Status FillForecastPage(const std::map<std::string, v1::Forecast>& all, int page_size,
                              const std::string& page_token, v1::ListForecastsResponse* out);

}  // namespace zermelo::server
