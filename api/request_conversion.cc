#include "api/request_conversion.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>

#include <google/protobuf/util/time_util.h>

#include "api/spread_conversion.h"
#include "core/common/format.h"
#include "core/common/safe_text.h"
#include "core/cost/edge_cost.h"
#include "core/mission/mission_defaults.h"
#include "core/zones/keep_out_geojson.h"

namespace zermelo::api {
namespace {

using core::InvalidArgument;
using core::Result;
using core::Status;
using google::protobuf::util::TimeUtil;

std::string Field(std::string_view parent, std::string_view child) {
  std::string name(parent);
  name += '.';
  name += child;
  return name;
}

std::string Indexed(std::string_view name, int k) {
  return std::string(name) + "[" + std::to_string(k) + "]";
}

Status Finite(double value, const std::string& field) {
  if (std::isfinite(value)) return core::OkStatus();
  return InvalidArgument(field + ": must be finite (got " + core::FormatNumber(value) + ")");
}

// Analytic field times: within +-bound, where a double resolves a plan (core::kMaxAnalyticTime).
Status AnalyticTime(double value, double bound, const std::string& field) {
  if (Status s = Finite(value, field); !s.ok()) return s;
  if (std::abs(value) <= bound) return core::OkStatus();
  return InvalidArgument(field + ": must be within +-" + core::FormatNumber(bound) +
                         ", where double precision holds (got " + core::FormatNumber(value) + ")");
}

Status PositiveOrUnset(double value, const std::string& field) {
  if (value == 0.0 || (std::isfinite(value) && value > 0.0)) return core::OkStatus();
  return InvalidArgument(field + ": must be positive, or 0 for the default (got " +
                         core::FormatNumber(value) + ")");
}

core::AxisScheme ToAxis(v1::AxisScheme scheme) {
  switch (scheme) {
    case v1::AXIS_SCHEME_NEAREST:
      return core::AxisScheme::kNearest;
    case v1::AXIS_SCHEME_CUBIC:
      return core::AxisScheme::kCubic;
    case v1::AXIS_SCHEME_AKIMA:
      return core::AxisScheme::kAkima;
    default:  // UNSPECIFIED and LINEAR; unknown values are refused before
      return core::AxisScheme::kLinear;
  }
}

Status UnknownEnum(const std::string& field, int value) {
  return InvalidArgument(field + ": unknown value " + std::to_string(value));
}

core::SearchMethod ToMethod(v1::SearchMethod method) {
  switch (method) {
    case v1::SEARCH_METHOD_TVE:
      return core::SearchMethod::kTve;
    case v1::SEARCH_METHOD_ITVE:
      return core::SearchMethod::kItve;
    case v1::SEARCH_METHOD_ASTAR_TVE:
      return core::SearchMethod::kAStarTve;
    case v1::SEARCH_METHOD_ZTVE:
      return core::SearchMethod::kZTve;
    default:
      return core::SearchMethod::kZAStarTve;
  }
}

Status CheckEnums(const v1::MissionRequest& r) {
  if (!v1::SearchMethod_IsValid(r.method())) return UnknownEnum("method", r.method());
  if (!v1::PathQuality_IsValid(r.path())) return UnknownEnum("path", r.path());
  if (!v1::BeyondForecast_IsValid(r.beyond_forecast())) {
    return UnknownEnum("beyond_forecast", r.beyond_forecast());
  }
  if (Status s = ToCoreInterpolation(r.interpolation(), "interpolation").status(); !s.ok()) {
    return s;
  }
  std::map<int, int> first_of;  // format -> its first index
  for (int k = 0; k < r.exports_size(); ++k) {
    const v1::ExportFormat format = r.exports(k);
    if (format == v1::EXPORT_FORMAT_UNSPECIFIED || !v1::ExportFormat_IsValid(format)) {
      return InvalidArgument(Indexed("exports", k) + ": unknown format " + std::to_string(format));
    }
    // Each export is rendered in full: a repeated one multiplies the work and the answer's size.
    const auto [it, added] = first_of.emplace(format, k);
    if (!added) {
      return InvalidArgument(Indexed("exports", k) + ": " + v1::ExportFormat_Name(format) +
                             " is already asked for at " + Indexed("exports", it->second) +
                             " (at most one export per format)");
    }
  }
  return core::OkStatus();
}

// Echoed strings are bounded so that a request cannot make a large answer or status.
Status CheckTexts(const v1::MissionRequest& r) {
  if (r.title().size() > kMaxTitleBytes) {
    return InvalidArgument("title: at most " + std::to_string(kMaxTitleBytes) + " bytes (got " +
                           std::to_string(r.title().size()) + ")");
  }
  if (r.goals_goto().file_name().size() > kMaxFileNameBytes) {
    return InvalidArgument("goals_goto.file_name: at most " + std::to_string(kMaxFileNameBytes) +
                           " bytes (got " + std::to_string(r.goals_goto().file_name().size()) +
                           ")");
  }
  for (int k = 0; k < r.keep_out_size(); ++k) {
    if (r.keep_out(k).name().size() > kMaxFileNameBytes) {
      return InvalidArgument(Indexed("keep_out", k) + ".name: at most " +
                             std::to_string(kMaxFileNameBytes) + " bytes (got " +
                             std::to_string(r.keep_out(k).name().size()) + ")");
    }
  }
  return core::OkStatus();
}

// Every text's zones, in order; errors name the text by its name (or keep_out[k]).
Result<std::vector<core::KeepOutZone>> ToKeepOut(const v1::MissionRequest& r) {
  if (static_cast<std::size_t>(r.keep_out_size()) > core::kMaxKeepOutTexts) {
    return InvalidArgument("keep_out: at most " + std::to_string(core::kMaxKeepOutTexts) +
                           " texts (got " + std::to_string(r.keep_out_size()) + ")");
  }
  std::vector<core::KeepOutZone> zones;
  for (int k = 0; k < r.keep_out_size(); ++k) {
    const v1::KeepOutZone& text = r.keep_out(k);
    const std::string source = text.name().empty() ? Indexed("keep_out", k) : text.name();
    if (Status s = core::ParseKeepOutGeoJson(text.geojson(), source, zones); !s.ok()) {
      return InvalidArgument(Indexed("keep_out", k) + ": " + s.message());
    }
  }
  return zones;
}

Status CheckExportsFit(const v1::MissionRequest& r, const MissionForecast& forecast) {
  if (!forecast.analytic()) return core::OkStatus();
  for (int k = 0; k < r.exports_size(); ++k) {
    if (r.exports(k) != v1::EXPORT_FORMAT_SVG) {
      return InvalidArgument(Indexed("exports", k) + ": " + v1::ExportFormat_Name(r.exports(k)) +
                             " writes lon/lat, but " + core::QuoteText(forecast.id) +
                             " is an analytic field in its own frame (only EXPORT_FORMAT_SVG)");
    }
  }
  return core::OkStatus();
}

Status AddGotoGoals(const v1::GotoText& goto_text, std::vector<core::Vec2>& goals) {
  const std::string name =
      goto_text.file_name().empty() ? "goals_goto" : core::QuoteText(goto_text.file_name());
  Result<core::GotoList> list = core::ParseGotoList(goto_text.text(), name);
  if (!list.ok()) return InvalidArgument("goals_goto: " + list.status().message());
  for (const core::LonLat& p : list->waypoints) goals.emplace_back(p.lon_deg, p.lat_deg);
  return core::OkStatus();
}

Result<std::vector<core::Vec2>> ToGoals(const v1::MissionRequest& r, bool analytic,
                                        const MissionForecast& forecast, int max_goals) {
  std::vector<core::Vec2> goals;
  for (int k = 0; k < r.goals_size(); ++k) {
    Result<core::Vec2> goal = ToCorePoint(r.goals(k), analytic, Indexed("goals", k));
    if (!goal.ok()) return goal.status();
    goals.push_back(*goal);
  }
  if (r.has_goals_goto()) {
    if (analytic) {
      return InvalidArgument("goals_goto: a goto list holds lon/lat, but " +
                             core::QuoteText(forecast.id) +
                             " is an analytic field in its own frame");
    }
    if (Status s = AddGotoGoals(r.goals_goto(), goals); !s.ok()) return s;
  }
  if (goals.empty()) return InvalidArgument("goals: at least one goal (or goals_goto) is needed");
  if (static_cast<int>(goals.size()) > max_goals) {
    return InvalidArgument("goals: at most " + std::to_string(max_goals) +
                           " goals per mission on this server (got " +
                           std::to_string(goals.size()) + ")");
  }
  return goals;
}

Result<std::optional<core::DiveProfile>> ToDive(const v1::MissionRequest& r, bool analytic) {
  if (!r.has_dive()) return std::optional<core::DiveProfile>();
  if (analytic) return InvalidArgument("dive: analytic fields have no depth");
  core::DiveProfile dive;
  dive.climb_to_m = r.dive().climb_to_m();
  dive.dive_to_m = r.dive().dive_to_m();
  if (r.dive().vertical_speed_mps() != 0.0) {
    dive.vertical_speed_mps = r.dive().vertical_speed_mps();
  }
  if (r.dive().has_floor_margin_m()) dive.floor_margin_m = r.dive().floor_margin_m().value();
  if (Status s = dive.Validate(); !s.ok()) return InvalidArgument("dive." + s.message());
  return std::optional<core::DiveProfile>(dive);
}

Status ApplyPlanner(const v1::MissionRequest& r, bool analytic, core::MissionRequest& m) {
  if (Status s = PositiveOrUnset(r.grid_spacing_m(), "grid_spacing_m"); !s.ok()) return s;
  if (Status s = PositiveOrUnset(r.tolerance(), "tolerance"); !s.ok()) return s;
  if (r.tolerance() != 0.0 &&
      !(r.tolerance() >= core::kMinRelativeTolerance && r.tolerance() < kMaxTolerance)) {
    return InvalidArgument("tolerance: must be within [" +
                           core::FormatNumber(core::kMinRelativeTolerance) + ", " +
                           core::FormatNumber(kMaxTolerance) +
                           "), or 0 for 1e-5: tighter than that a double cannot tell (got " +
                           core::FormatNumber(r.tolerance()) + ")");
  }
  if (r.sectors() < 0 || r.sectors() > kMaxSectors) {
    return InvalidArgument("sectors: must be 1, 2 or 3, or 0 for 3 (got " +
                           std::to_string(r.sectors()) + ")");
  }
  if (!std::isfinite(r.corridor_width_m()) || r.corridor_width_m() < 0.0) {
    return InvalidArgument("corridor_width_m: must be >= 0 (got " +
                           core::FormatNumber(r.corridor_width_m()) + ")");
  }
  m.grid_spacing = r.grid_spacing_m() > 0.0 ? r.grid_spacing_m()
                   : analytic               ? core::kAnalyticDefaults.grid_spacing
                                            : core::kForecastDefaults.grid_spacing;
  m.sectors = r.sectors() == 0 ? 3 : r.sectors();
  m.search.method = ToMethod(r.method());
  if (r.tolerance() > 0.0) m.tolerance = r.tolerance();
  m.smooth = r.path() != v1::PATH_QUALITY_GRAPH;
  m.refine = r.path() == v1::PATH_QUALITY_REFINED;
  if (r.refine_max_waypoints() != 0) {
    if (!m.refine) {
      return InvalidArgument("refine_max_waypoints: needs path PATH_QUALITY_REFINED (got " +
                             std::to_string(r.refine_max_waypoints()) + ")");
    }
    if (r.refine_max_waypoints() < 2 || r.refine_max_waypoints() > core::kMaxRefinementWaypoints) {
      return InvalidArgument("refine_max_waypoints: must be 0 (16) or in [2, " +
                             std::to_string(core::kMaxRefinementWaypoints) + "] (got " +
                             std::to_string(r.refine_max_waypoints()) + ")");
    }
    m.refinement.max_waypoints = r.refine_max_waypoints();
  }
  if (r.corridor_width_m() > 0.0) m.corridor_width = r.corridor_width_m();
  m.beyond_forecast = r.beyond_forecast() == v1::BEYOND_FORECAST_HOLD_LAST
                          ? core::BeyondForecast::kHoldLast
                          : core::BeyondForecast::kFail;
  return core::OkStatus();
}

}  // namespace

Status CheckForecastId(std::string_view id, std::string_view field) {
  if (id.size() > kMaxFileNameBytes) {
    return InvalidArgument(std::string(field) + ": at most " + std::to_string(kMaxFileNameBytes) +
                           " bytes (got " + std::to_string(id.size()) + ": " + core::QuoteText(id) +
                           ")");
  }
  const bool control = std::any_of(id.begin(), id.end(), [](char c) {
    const auto byte = static_cast<unsigned char>(c);
    return byte < 0x20 || byte == 0x7F;
  });
  if (control || !core::IsValidUtf8(id)) {
    return InvalidArgument(std::string(field) + ": " + core::QuoteText(id) +
                           " holds control characters or is not UTF-8 (no forecast id does)");
  }
  return core::OkStatus();
}

Result<core::GotoListOptions> ToGotoOptions(const v1::GotoOptions& requested) {
  core::GotoListOptions options;
  // list_number 0 means 10 only when nothing else is set (a zero list number is a real list).
  if (requested.list_number() != 0 || requested.max_waypoints_per_file() != 0 ||
      requested.capture_radius_m() != 0.0) {
    options.list_number = requested.list_number();
  }
  if (requested.max_waypoints_per_file() != 0) {
    options.max_waypoints_per_file = requested.max_waypoints_per_file();
  }
  if (requested.capture_radius_m() != 0.0) options.capture_radius_m = requested.capture_radius_m();
  if (Status s = options.Validate(); !s.ok()) return InvalidArgument("goto_options." + s.message());
  return options;
}

Result<core::InterpolationOptions> ToCoreInterpolation(const v1::Interpolation& interpolation,
                                                       std::string_view field) {
  if (!v1::SpaceScheme_IsValid(interpolation.space())) {
    return UnknownEnum(Field(field, "space"), interpolation.space());
  }
  if (!v1::AxisScheme_IsValid(interpolation.depth())) {
    return UnknownEnum(Field(field, "depth"), interpolation.depth());
  }
  if (!v1::AxisScheme_IsValid(interpolation.time())) {
    return UnknownEnum(Field(field, "time"), interpolation.time());
  }
  core::InterpolationOptions options;
  switch (interpolation.space()) {
    case v1::SPACE_SCHEME_NEAREST:
      options.space = core::SpaceScheme::kNearest;
      break;
    case v1::SPACE_SCHEME_BICUBIC:
      options.space = core::SpaceScheme::kBicubic;
      break;
    default:  // UNSPECIFIED and BILINEAR
      options.space = core::SpaceScheme::kBilinear;
      break;
  }
  options.depth = ToAxis(interpolation.depth());
  options.time = ToAxis(interpolation.time());
  return options;
}

Result<core::Vec2> ToCorePoint(const v1::Position& position, bool analytic,
                               std::string_view field) {
  switch (position.point_case()) {
    case v1::Position::kGeo: {
      if (analytic) {
        return InvalidArgument(std::string(field) +
                               ": this forecast is an analytic field in its own frame: give "
                               "frame {x, y}, not geo");
      }
      const v1::GeoPoint& p = position.geo();
      const std::string geo = Field(field, "geo");
      if (Status s = Finite(p.lon_deg(), Field(geo, "lon_deg")); !s.ok()) return s;
      if (Status s = Finite(p.lat_deg(), Field(geo, "lat_deg")); !s.ok()) return s;
      if (p.lon_deg() < -180.0 || p.lon_deg() > 180.0) {
        return InvalidArgument(Field(geo, "lon_deg") + ": must be within -180..180 (got " +
                               core::FormatNumber(p.lon_deg()) + ")");
      }
      if (p.lat_deg() <= -90.0 || p.lat_deg() >= 90.0) {
        return InvalidArgument(Field(geo, "lat_deg") + ": must be inside (-90, 90) (got " +
                               core::FormatNumber(p.lat_deg()) + ")");
      }
      return core::Vec2(p.lon_deg(), p.lat_deg());
    }
    case v1::Position::kFrame: {
      if (!analytic) {
        return InvalidArgument(std::string(field) +
                               ": this forecast is geographic: give geo {lon_deg, lat_deg}, "
                               "not frame");
      }
      const std::string frame = Field(field, "frame");
      if (Status s = Finite(position.frame().x(), Field(frame, "x")); !s.ok()) return s;
      if (Status s = Finite(position.frame().y(), Field(frame, "y")); !s.ok()) return s;
      return core::Vec2(position.frame().x(), position.frame().y());
    }
    case v1::Position::POINT_NOT_SET:
      break;
  }
  return InvalidArgument(std::string(field) + ": missing (set geo or frame)");
}

Result<double> ToCoreTime(const v1::Time& time, bool analytic, std::string_view field) {
  const std::string name(field);
  switch (time.kind_case()) {
    case v1::Time::kUtc: {
      if (analytic) return InvalidArgument(name + ": an analytic field takes field_time, not utc");
      const auto& t = time.utc();
      if (t.nanos() < 0 || t.nanos() > 999999999) {
        return InvalidArgument(name + ".utc.nanos: must be within 0..999999999");
      }
      if (t.seconds() < TimeUtil::kTimestampMinSeconds ||
          t.seconds() > TimeUtil::kTimestampMaxSeconds) {
        return InvalidArgument(name + ".utc.seconds: must be within years 0001 to 9999 (got " +
                               std::to_string(t.seconds()) + ")");
      }
      return static_cast<double>(t.seconds()) + 1e-9 * t.nanos();
    }
    case v1::Time::kFieldTime:
      if (!analytic) {
        return InvalidArgument(name + ": a gridded forecast takes utc, not field_time");
      }
      if (Status s = AnalyticTime(time.field_time(), core::kMaxAnalyticTime, name + ".field_time");
          !s.ok()) {
        return s;
      }
      return time.field_time();
    case v1::Time::KIND_NOT_SET:
      break;
  }
  return InvalidArgument(name + ": missing (set utc or field_time)");
}

Result<double> ToCoreSpan(const v1::TimeSpan& span, bool analytic, std::string_view field) {
  const std::string name(field);
  switch (span.kind_case()) {
    case v1::TimeSpan::kDuration:
      if (analytic) {
        return InvalidArgument(name + ": an analytic field takes field_time, not duration");
      }
      {
        const auto& d = span.duration();
        const bool valid = d.seconds() >= TimeUtil::kDurationMinSeconds &&
                           d.seconds() <= TimeUtil::kDurationMaxSeconds &&
                           d.nanos() > -1000000000 && d.nanos() < 1000000000 &&
                           !(d.seconds() > 0 && d.nanos() < 0) &&
                           !(d.seconds() < 0 && d.nanos() > 0);
        if (!valid) {
          return InvalidArgument(name + ".duration: not a valid Duration (seconds within +-" +
                                 std::to_string(TimeUtil::kDurationMaxSeconds) +
                                 ", nanos within +-999999999 and of the same sign)");
        }
        return static_cast<double>(d.seconds()) + 1e-9 * d.nanos();
      }
    case v1::TimeSpan::kFieldTime:
      if (!analytic) {
        return InvalidArgument(name + ": a gridded forecast takes duration, not field_time");
      }
      // A span between two bounded times.
      if (Status s =
              AnalyticTime(span.field_time(), 2.0 * core::kMaxAnalyticTime, name + ".field_time");
          !s.ok()) {
        return s;
      }
      return span.field_time();
    case v1::TimeSpan::KIND_NOT_SET:
      break;
  }
  return InvalidArgument(name + ": missing (set duration or field_time)");
}

Result<core::MissionRequest> ToCoreMission(const v1::MissionRequest& r,
                                           const MissionForecast& forecast,
                                           const MissionLimits& limits) {
  const bool analytic = forecast.analytic();
  if (Status s = CheckEnums(r); !s.ok()) return s;
  if (Status s = CheckTexts(r); !s.ok()) return s;
  if (Status s = CheckExportsFit(r, forecast); !s.ok()) return s;
  // Checked before planning, so that a bad option does not cost a whole plan.
  if (Status s = ToGotoOptions(r.goto_options()).status(); !s.ok()) return s;
  core::MissionRequest m;
  if (analytic) {
    m.source = core::AnalyticSource{forecast.id, forecast.field, nullptr};
  } else {
    m.source = core::ForecastSource{forecast.id, *forecast.grid,
                                    *ToCoreInterpolation(r.interpolation(), "interpolation")};
  }
  Result<core::Vec2> start = ToCorePoint(r.start(), analytic, "start");
  if (!start.ok()) return start.status();
  m.start = *start;
  Result<std::vector<core::Vec2>> goals = ToGoals(r, analytic, forecast, limits.max_goals);
  if (!goals.ok()) return goals.status();
  m.goals = std::move(*goals);
  if (r.has_depart()) {
    Result<double> depart = ToCoreTime(r.depart(), analytic, "depart");
    if (!depart.ok()) return depart.status();
    m.depart_time = *depart;
  }
  if (!(std::isfinite(r.speed_mps()) && r.speed_mps() > 0.0)) {
    return InvalidArgument("speed_mps: must be positive (got " + core::FormatNumber(r.speed_mps()) +
                           ")");
  }
  if (!analytic && r.speed_mps() > core::kMaxForecastSpeedMps) {
    return InvalidArgument("speed_mps: at most " + core::FormatNumber(core::kMaxForecastSpeedMps) +
                           " m/s through the water (got " + core::FormatNumber(r.speed_mps()) +
                           "; a glider flies 0.2 to 0.5)");
  }
  m.speed = r.speed_mps();
  Result<std::optional<core::DiveProfile>> dive = ToDive(r, analytic);
  if (!dive.ok()) return dive.status();
  m.dive = *dive;
  if (Status s = ApplyPlanner(r, analytic, m); !s.ok()) return s;
  Result<std::vector<core::KeepOutZone>> keep_out = ToKeepOut(r);
  if (!keep_out.ok()) return keep_out.status();
  m.keep_out = std::move(*keep_out);
  m.water.min_depth_m = r.min_depth_m();
  m.water.coast_margin_m = r.coast_margin_m();
  if (Status s = m.water.Validate(); !s.ok()) return s;
  if (!r.bathymetry().empty()) {
    if (analytic) {
      return InvalidArgument("bathymetry: " + forecast.id +
                             " is an analytic field, with no sea floor");
    }
    if (!forecast.bathymetry) {
      return InvalidArgument("bathymetry: " + core::QuoteText(r.bathymetry()) +
                             " names a file this call does not read (PlanMission and "
                             "OptimizeDeparture do)");
    }
    m.bathymetry = forecast.bathymetry;
  }
  Result<std::optional<core::EtaSpreadOptions>> spread =
      ToCoreEtaSpread(r.eta_spread(), limits.max_spread_members);
  if (!spread.ok()) return spread.status();
  m.eta_spread = *spread;
  m.max_vertices = limits.max_grid_vertices;
  return m;
}

Result<core::DepartureWindow> ToCoreWindow(const v1::DepartureWindow& w,
                                           const MissionForecast& forecast,
                                           const MissionLimits& limits) {
  const bool analytic = forecast.analytic();
  Result<double> begin = ToCoreTime(w.begin(), analytic, "window.begin");
  if (!begin.ok()) return begin.status();
  Result<double> end = ToCoreTime(w.end(), analytic, "window.end");
  if (!end.ok()) return end.status();
  Result<double> step = ToCoreSpan(w.step(), analytic, "window.step");
  if (!step.ok()) return step.status();
  if (*end < *begin) return InvalidArgument("window.end: must not be before window.begin");
  if (!(*step > 0.0)) {
    return InvalidArgument("window.step: must be positive (got " + core::FormatNumber(*step) + ")");
  }
  const double samples = std::floor((*end - *begin) / *step) + 1.0;
  if (samples > limits.max_departure_samples) {
    return InvalidArgument("window: " + core::FormatNumber(samples) +
                           " departures to sample, above this server's limit of " +
                           std::to_string(limits.max_departure_samples) +
                           " (widen window.step or shorten the window)");
  }
  core::DepartureWindow window;
  window.begin = *begin;
  window.end = *end;
  window.step = *step;
  if (w.has_tolerance()) {
    Result<double> tolerance = ToCoreSpan(w.tolerance(), analytic, "window.tolerance");
    if (!tolerance.ok()) return tolerance.status();
    if (!(*tolerance > 0.0)) return InvalidArgument("window.tolerance: must be positive");
    window.time_tolerance = *tolerance;
  }
  if (Status s = PositiveOrUnset(w.sample_grid_spacing_m(), "window.sample_grid_spacing_m");
      !s.ok()) {
    return s;
  }
  window.sample_grid_spacing = w.sample_grid_spacing_m();
  return window;
}

}  // namespace zermelo::api
