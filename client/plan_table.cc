#include "client/plan_table.h"

#include <array>
#include <cinttypes>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "client/cycle_text.h"
#include "client/enum_text.h"
#include "client/shown_text.h"
#include "client/text_table.h"
#include "client/time_text.h"
#include "core/common/format.h"

namespace zermelo::client {
namespace {

namespace v1 = zermelo::v1;

constexpr double kPi = 3.14159265358979323846;

// Clockwise from north, 0..360, of a vector (east, north).
double DirectionDeg(double east, double north) {
  const double degrees = std::atan2(east, north) * 180.0 / kPi;
  return degrees < 0.0 ? degrees + 360.0 : degrees;
}

std::string Degrees3(double degrees) {
  const double wrapped = std::fmod(std::fmod(degrees, 360.0) + 360.0, 360.0);
  std::array<char, 16> buffer{};
  std::snprintf(buffer.data(), buffer.size(), "%03.0f",
                std::round(wrapped) >= 360.0 ? 0.0 : wrapped);
  return buffer.data();
}

bool IsAnalytic(const v1::Plan& plan) {
  return !plan.waypoints().empty() && plan.waypoints(0).position().has_frame();
}

// A time or a span as one number: seconds (UTC) or the field's own units.
double TimeValue(const v1::Time& time) {
  return time.has_utc() ? static_cast<double>(time.utc().seconds()) + time.utc().nanos() * 1e-9
                        : time.field_time();
}
double SpanValue(const v1::TimeSpan& span) {
  return span.has_duration() ? ToSeconds(span.duration()) : span.field_time();
}

// "4000 m" (or "0.4" in an analytic frame): the grid `request` flew `sample` on; "" if unknown.
std::string GridOf(const v1::DepartureSample& sample, const v1::OptimizeDepartureRequest& request) {
  const double mission = request.mission().grid_spacing_m();
  const double sampled = request.window().sample_grid_spacing_m();
  const double spacing = sample.refinement() || sampled <= 0.0 ? mission : sampled;
  if (spacing <= 0.0) return "";
  return core::FormatNumber(spacing) + (sample.depart().has_field_time() ? "" : " m");
}

// "start" or "end" when `best` is within a tenth of a step of that edge of `window`, else "".
std::string WindowEdge(const v1::Time& best, const v1::DepartureWindow& window) {
  if (!window.has_begin() || !window.has_end() || !window.has_step()) return "";
  const double tolerance = SpanValue(window.step()) / 10.0;
  const double t = TimeValue(best);
  if (std::fabs(t - TimeValue(window.begin())) <= tolerance) return "start";
  if (std::fabs(t - TimeValue(window.end())) <= tolerance) return "end";
  return "";
}

}  // namespace

std::string FormatDdmm(double decimal_deg, bool latitude) {
  constexpr std::int64_t kUnitsPerMinute = 10000;
  constexpr std::int64_t kUnitsPerDegree = 60 * kUnitsPerMinute;
  if (!std::isfinite(decimal_deg)) return "nan";
  const std::int64_t units =
      std::llround(std::fabs(decimal_deg) * static_cast<double>(kUnitsPerDegree));
  const std::int64_t degrees = units / kUnitsPerDegree;
  const std::int64_t minute_units = units % kUnitsPerDegree;
  const bool negative = decimal_deg < 0.0 && units != 0;
  std::array<char, 40> buffer{};
  const int written = std::snprintf(
      buffer.data(), buffer.size(), "%s%0*" PRId64 "%02" PRId64 ".%04" PRId64, negative ? "-" : "",
      latitude ? 2 : 3, degrees, minute_units / kUnitsPerMinute, minute_units % kUnitsPerMinute);
  return {buffer.data(), static_cast<std::size_t>(written)};
}

std::string FormatTime(const v1::Time& time) {
  switch (time.kind_case()) {
    case v1::Time::kUtc:
      return FormatRfc3339(time.utc());
    case v1::Time::kFieldTime:
      return "t=" + FormatFieldTime(time.field_time());
    case v1::Time::KIND_NOT_SET:
      break;
  }
  return "-";
}

std::string FormatSpan(const v1::TimeSpan& span) {
  switch (span.kind_case()) {
    case v1::TimeSpan::kDuration:
      return FormatTravelTime(ToSeconds(span.duration()));
    case v1::TimeSpan::kFieldTime:
      return FormatFieldTime(span.field_time());
    case v1::TimeSpan::KIND_NOT_SET:
      break;
  }
  return "-";
}

std::string FormatWaypointTable(const v1::Plan& plan, TableForm form) {
  const bool analytic = IsAnalytic(plan);
  std::vector<std::string> header;
  if (analytic) {
    header = {"#", "x", "y", "time", "steer", "course", "leg", "current", "goal"};
  } else {
    header = {"#",       "lon",      "lat", "lon DDMM", "lat DDMM", "arrival (UTC)",
              "steer T", "course T", "leg", "current",  "goal"};
  }
  std::vector<std::vector<std::string>> rows;
  for (int k = 0; k < plan.waypoints_size(); ++k) {
    const v1::Waypoint& waypoint = plan.waypoints(k);
    std::vector<std::string> row = {std::to_string(k)};
    if (analytic) {
      row.push_back(core::FormatFixed(waypoint.position().frame().x(), 4));
      row.push_back(core::FormatFixed(waypoint.position().frame().y(), 4));
      row.push_back(waypoint.arrival().has_field_time()
                        ? FormatFieldTime(waypoint.arrival().field_time())
                        : FormatTime(waypoint.arrival()));
    } else {
      const v1::GeoPoint& geo = waypoint.position().geo();
      row.push_back(core::FormatFixed(geo.lon_deg(), 5));
      row.push_back(core::FormatFixed(geo.lat_deg(), 5));
      row.push_back(FormatDdmm(geo.lon_deg(), false));
      row.push_back(FormatDdmm(geo.lat_deg(), true));
      row.push_back(FormatTime(waypoint.arrival()));
    }
    if (k > 0 && k - 1 < plan.legs_size()) {
      const v1::Leg& leg = plan.legs(k - 1);
      const double current_mps = std::hypot(leg.current_east_mps(), leg.current_north_mps());
      row.push_back(Degrees3(leg.heading_deg()));
      row.push_back(Degrees3(leg.course_deg()));
      row.push_back(FormatSpan(leg.duration()));
      row.push_back(core::FormatFixed(current_mps, 2) + (analytic ? " to " : " m/s to ") +
                    Degrees3(DirectionDeg(leg.current_east_mps(), leg.current_north_mps())));
    } else {
      row.insert(row.end(), {"", "", "", ""});
    }
    row.emplace_back(waypoint.is_goal() ? "*" : "");
    rows.push_back(std::move(row));
  }
  const std::vector<bool> right =
      analytic ? std::vector<bool>{true, true, true, true, true, true}
               : std::vector<bool>{true, true, true, true, true, false, true, true};
  return FormatTable(header, rows, right, form);
}

std::string FormatEtaLine(const v1::Plan& plan) {
  return "ETA " + FormatTime(plan.arrival()) + " (travel " + FormatSpan(plan.travel_time()) + ", " +
         std::to_string(plan.waypoints_size()) + " waypoints)";
}

std::string FormatStageTimesLine(const v1::Plan& plan) {
  const v1::PlanStats& stats = plan.stats();
  if (!stats.has_smoothed_travel_time() && !stats.has_refined_travel_time()) return "";
  std::string line = "travel times: graph " + FormatSpan(stats.graph_travel_time());
  if (stats.has_smoothed_travel_time()) {
    line += ", smoothed " + FormatSpan(stats.smoothed_travel_time());
  }
  if (stats.has_refined_travel_time()) {
    line += ", refined " + FormatSpan(stats.refined_travel_time());
  }
  if (stats.has_optimal_control_travel_time()) {
    line += ", optimal control " + FormatSpan(stats.optimal_control_travel_time());
  }
  if (stats.refinement_control_size() > 0) {
    std::string seeds;
    for (const std::string& seed : stats.refinement_control()) {
      seeds += (seeds.empty() ? "" : ",") + Shown(seed);
    }
    line += " (seed " + seeds + ")";
  }
  return line + "\n";
}

std::string FormatEtaSpreadLines(const v1::EtaSpread& spread) {
  std::string text = "ETA spread (" + std::to_string(spread.members()) + " members, seed " +
                     std::to_string(spread.seed()) + "): P10 " + FormatTime(spread.arrival_p10()) +
                     "  P50 " + FormatTime(spread.arrival_p50()) + "  P90 " +
                     FormatTime(spread.arrival_p90()) + "\n";
  text += "  travel P10 " + FormatSpan(spread.travel_p10()) + ", P50 " +
          FormatSpan(spread.travel_p50()) + ", P90 " + FormatSpan(spread.travel_p90()) +
          "; earliest " + FormatTime(spread.arrival_min()) + ", latest " +
          FormatTime(spread.arrival_max()) + "\n";
  const double percent = std::round(1000.0 * spread.cannot_fly_fraction()) / 10.0;
  text += "  " + std::to_string(spread.cannot_fly()) + " of " + std::to_string(spread.finished()) +
          " members cannot fly the route (" + core::FormatNumber(percent) + "%)\n";
  if (spread.finished() < spread.members()) {
    text += "  stopped (" + TerminationText(spread.termination()) + ") after " +
            std::to_string(spread.finished()) + " of " + std::to_string(spread.members()) +
            " members: the spread is of those\n";
  }
  return text;
}

std::string FormatPlanResult(const v1::PlanResult& result) {
  std::string text;
  if (result.outcome() != v1::OUTCOME_REACHED && result.outcome() != v1::OUTCOME_APPROXIMATE) {
    text += OutcomeText(result.outcome()) + ": " +
            (result.reason().empty() ? std::string("no reason given") : Shown(result.reason())) +
            "\n";
  } else {
    if (result.outcome() == v1::OUTCOME_APPROXIMATE) {
      // First, so that no one flies it thinking it is the full pipeline's plan.
      const v1::PlanStats& stats = result.plan().stats();
      text += "APPROXIMATE: " + TerminationText(stats.termination()) + " during " +
              StageText(stats.termination_stage()) +
              "; the route found until then (flyable, reaching every goal)\n";
    }
    text += FormatWaypointTable(result.plan());
    text += FormatEtaLine(result.plan()) + "\n";
    text += FormatStageTimesLine(result.plan());
    if (result.has_eta_spread()) text += FormatEtaSpreadLines(result.eta_spread());
  }
  if (result.plan().has_forecast_cycle()) text += FormatCycleLine(result.plan().forecast_cycle());
  for (const std::string& warning : result.plan().warnings()) {
    text += "warning: " + Shown(warning) + "\n";
  }
  return text;
}

std::string FormatDepartureSample(const v1::DepartureSample& sample,
                                  const v1::OptimizeDepartureRequest& request) {
  std::string line = "depart " + FormatTime(sample.depart());
  if (sample.has_travel_time()) {
    line += "  travel " + FormatSpan(sample.travel_time());
  } else {
    line += "  excluded: " + (sample.excluded_reason().empty() ? std::string("no reason given")
                                                               : Shown(sample.excluded_reason()));
  }
  if (sample.refinement()) line += "  (refinement)";
  const std::string grid = GridOf(sample, request);
  if (!grid.empty()) line += "  grid " + grid;
  return line;
}

std::string FormatDepartureResult(const v1::DepartureResult& result,
                                  const v1::OptimizeDepartureRequest& request) {
  std::string text = "best departure " + FormatTime(result.best_depart()) + " (travel " +
                     FormatSpan(result.best_travel_time()) + ", " +
                     std::to_string(result.searches()) + " departures evaluated)\n";
  if (const std::string edge = WindowEdge(result.best_depart(), request.window()); !edge.empty()) {
    text += "warning: the best departure is at the window's " + edge +
            ": the optimum may lie outside it; widen --window to see\n";
  }
  int sampled = 0;
  for (const v1::DepartureSample& sample : result.samples()) sampled += sample.refinement() ? 0 : 1;
  if (sampled < result.samples_planned()) {
    text += "cut short: " + std::to_string(sampled) + " of " +
            std::to_string(result.samples_planned()) + " samples done\n";
  }
  std::vector<std::vector<std::string>> rows;
  for (const v1::DepartureSample& sample : result.samples()) {
    rows.push_back({FormatTime(sample.depart()),
                    sample.has_travel_time() ? FormatSpan(sample.travel_time()) : "-",
                    GridOf(sample, request),
                    sample.has_travel_time() ? (sample.refinement() ? "refinement" : "")
                                             : "excluded: " + sample.excluded_reason()});
  }
  text += FormatTable({"depart", "travel", "grid", "note"}, rows, {false, true, true});
  text += FormatPlanResult(result.plan());
  return text;
}

}  // namespace zermelo::client
