#include "core/spread/spread_text.h"

#include <cmath>
#include <optional>

#include "core/common/format.h"

namespace zermelo::core {
namespace {

std::string TravelText(const std::optional<double>& arrival, double depart, bool geographic) {
  if (!arrival) return "\u2014";
  const double travel = *arrival - depart;
  return geographic ? FormatFixed(travel / 3600.0, 1) + " h" : FormatFixed(travel, 3);
}

}  // namespace

std::string EtaSpreadLine(const EtaSpread& spread, bool geographic) {
  const ArrivalSummary& a = spread.arrival;
  std::string out = "ETA spread of " + std::to_string(spread.members) + " members";
  if (spread.finished < spread.members) {
    out += " (stopped after " + std::to_string(spread.finished) + ")";
  }
  out += ": P10 " + TravelText(a.p10, spread.depart_time, geographic) + " \u00b7 P50 " +
         TravelText(a.p50, spread.depart_time, geographic) + " \u00b7 P90 " +
         TravelText(a.p90, spread.depart_time, geographic) + " \u00b7 " +
         FormatNumber(std::round(100.0 * spread.failed_fraction() * 10.0) / 10.0) + "% cannot fly";
  return out;
}

}  // namespace zermelo::core
