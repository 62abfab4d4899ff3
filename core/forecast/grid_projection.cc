#include "core/forecast/grid_projection.h"

#include <cmath>
#include <numbers>
#include <optional>
#include <utility>

#include <GeographicLib/Geodesic.hpp>
#include <proj.h>

#include "core/common/format.h"
#include "core/common/status_macros.h"

namespace zermelo::core {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

// Half the baseline of the centred difference in XAxisAngleRad. Its truncation error is of order
// (step / earth radius)^2, negligible at 10 m, and the longer baseline keeps rounding and PROJ's
// iterative ellipsoidal inverses from showing: at 10 m the angle matches the closed form of a
// polar stereographic projection, and proj_factors' meridian convergence for stere and lcc on
// WGS84, to about 1e-9 rad.
constexpr double kAngleStepM = 10.0;

struct ContextDeleter {
  void operator()(PJ_CONTEXT* ctx) const { proj_context_destroy(ctx); }
};
struct PjDeleter {
  void operator()(PJ* pj) const { proj_destroy(pj); }
};
using ContextPtr = std::unique_ptr<PJ_CONTEXT, ContextDeleter>;
using PjPtr = std::unique_ptr<PJ, PjDeleter>;

}  // namespace

struct GridProjection::State {
  // Declared first so that it is destroyed last, after every PJ made in it.
  ContextPtr ctx;
  PjPtr crs;
  // (x, y) in the CRS's axis unit, easting first, to (lon, lat) in degrees, longitude first.
  PjPtr to_lon_lat;
  double axis_unit_m = 1.0;
  double semi_major_axis_m = 0.0;
  double flattening = 0.0;
  std::optional<GeographicLib::Geodesic> geodesic;
  std::string last_log;  // PROJ's latest error message, for our Status instead of stderr

  // PROJ's reason for the latest failure in this context.
  std::string Reason() const {
    const int err = proj_context_errno(ctx.get());
    const std::string code = err != 0 ? proj_context_errno_string(ctx.get(), err) : "";
    if (last_log.empty()) return code.empty() ? "unknown PROJ error" : code;
    return code.empty() ? last_log : code + " (" + last_log + ")";
  }
};

namespace {

void CaptureLog(void* app_data, int level, const char* message) {
  if (level > PJ_LOG_ERROR || message == nullptr) return;
  static_cast<std::string*>(app_data)->assign(message);
}

}  // namespace

GridProjection::GridProjection(std::unique_ptr<State> state) : state_(std::move(state)) {}
GridProjection::GridProjection(GridProjection&& other) noexcept = default;
GridProjection& GridProjection::operator=(GridProjection&& other) noexcept = default;
GridProjection::~GridProjection() = default;

Result<GridProjection> GridProjection::Create(const std::string& definition) {
  auto state = std::make_unique<State>();
  state->ctx.reset(proj_context_create());
  if (state->ctx == nullptr) return Internal("PROJ: cannot create a context");
  PJ_CONTEXT* ctx = state->ctx.get();
  proj_log_func(ctx, &state->last_log, &CaptureLog);
  const auto fail = [&](const std::string& what) {
    return InvalidArgument("PROJ definition '" + definition + "' " + what + ": " + state->Reason());
  };
  std::string crs_definition = definition;
  if (definition.starts_with('+') && definition.find("+type=crs") == std::string::npos) {
    crs_definition += " +type=crs";
  }
  state->crs.reset(proj_create(ctx, crs_definition.c_str()));
  if (state->crs == nullptr) return fail("is rejected by PROJ");
  if (proj_get_type(state->crs.get()) != PJ_TYPE_PROJECTED_CRS) {
    return InvalidArgument("PROJ definition '" + definition + "' is not a projected CRS");
  }
  const PjPtr geographic(proj_crs_get_geodetic_crs(ctx, state->crs.get()));
  if (geographic == nullptr) return fail("has no geodetic CRS");
  const PjPtr transform(
      proj_create_crs_to_crs_from_pj(ctx, state->crs.get(), geographic.get(), nullptr, nullptr));
  if (transform == nullptr) return fail("cannot be inverted");
  state->to_lon_lat.reset(proj_normalize_for_visualization(ctx, transform.get()));
  if (state->to_lon_lat == nullptr) return fail("cannot be normalised to (x, y) -> (lon, lat)");

  const PjPtr cs(proj_crs_get_coordinate_system(ctx, state->crs.get()));
  if (cs == nullptr || proj_cs_get_axis_info(ctx, cs.get(), 0, nullptr, nullptr, nullptr,
                                             &state->axis_unit_m, nullptr, nullptr, nullptr) == 0) {
    return fail("has no readable axis unit");
  }
  const PjPtr ellipsoid(proj_get_ellipsoid(ctx, state->crs.get()));
  double semi_minor_m = 0.0;
  int semi_minor_computed = 0;
  double inverse_flattening = 0.0;
  if (ellipsoid == nullptr ||
      proj_ellipsoid_get_parameters(ctx, ellipsoid.get(), &state->semi_major_axis_m, &semi_minor_m,
                                    &semi_minor_computed, &inverse_flattening) == 0) {
    return fail("has no readable ellipsoid");
  }
  state->flattening = (state->semi_major_axis_m - semi_minor_m) / state->semi_major_axis_m;
  state->geodesic.emplace(state->semi_major_axis_m, state->flattening);
  return GridProjection(std::move(state));
}

Result<LonLatDeg> GridProjection::ToLonLat(ProjectedXyM xy) const {
  PJ* pj = state_->to_lon_lat.get();
  proj_errno_reset(pj);
  const PJ_COORD out = proj_trans(
      pj, PJ_FWD, proj_coord(xy.x_m / state_->axis_unit_m, xy.y_m / state_->axis_unit_m, 0, 0));
  if (proj_errno(pj) != 0 || !std::isfinite(out.xy.x) || !std::isfinite(out.xy.y)) {
    return InvalidArgument("PROJ cannot unproject (x, y) = (" + FormatNumber(xy.x_m) + ", " +
                           FormatNumber(xy.y_m) + ") m: " + state_->Reason());
  }
  return LonLatDeg{std::remainder(out.xy.x, 360.0), out.xy.y};
}

Result<ProjectedXyM> GridProjection::ToProjected(LonLatDeg lon_lat) const {
  PJ* pj = state_->to_lon_lat.get();
  proj_errno_reset(pj);
  const PJ_COORD out = proj_trans(pj, PJ_INV, proj_coord(lon_lat.lon_deg, lon_lat.lat_deg, 0, 0));
  if (proj_errno(pj) != 0 || !std::isfinite(out.xy.x) || !std::isfinite(out.xy.y)) {
    return InvalidArgument("PROJ cannot project (lon, lat) = (" + FormatNumber(lon_lat.lon_deg) +
                           ", " + FormatNumber(lon_lat.lat_deg) + ") deg: " + state_->Reason());
  }
  return ProjectedXyM{out.xy.x * state_->axis_unit_m, out.xy.y * state_->axis_unit_m};
}

// Why a geodesic azimuth between unprojected neighbours rather than proj_factors' meridian
// convergence: it measures the x axis itself, in the frame the velocities are rotated to, for any
// projection PROJ can invert. The meridian convergence is the angle of grid north, which equals
// that of the x axis plus 90 degrees only where the projection is conformal, and its sign
// convention is easy to get backwards. The cost (two inversions and one geodesic per cell) is paid
// once at load time.
Result<double> GridProjection::XAxisAngleRad(ProjectedXyM xy) const {
  ASSIGN_OR_RETURN(auto before, ToLonLat({xy.x_m - kAngleStepM, xy.y_m}));
  ASSIGN_OR_RETURN(auto after, ToLonLat({xy.x_m + kAngleStepM, xy.y_m}));
  double azi1_deg = 0.0;
  double azi2_deg = 0.0;
  state_->geodesic->Inverse(before.lat_deg, before.lon_deg, after.lat_deg, after.lon_deg, azi1_deg,
                            azi2_deg);
  // Azimuths are clockwise from north; their mean is the direction at the midpoint, `xy`.
  const double mid_azimuth_deg = azi1_deg + 0.5 * std::remainder(azi2_deg - azi1_deg, 360.0);
  return std::remainder((90.0 - mid_azimuth_deg) * kDegToRad, 2.0 * std::numbers::pi);
}

Result<double> GridProjection::XAxisAngleRad(LonLatDeg lon_lat) const {
  ASSIGN_OR_RETURN(auto xy, ToProjected(lon_lat));
  return XAxisAngleRad(xy);
}

double GridProjection::DistanceM(LonLatDeg a, LonLatDeg b) const {
  double distance_m = 0.0;
  state_->geodesic->Inverse(a.lat_deg, a.lon_deg, b.lat_deg, b.lon_deg, distance_m);
  return distance_m;
}

double GridProjection::semi_major_axis_m() const {
  return state_->semi_major_axis_m;
}
double GridProjection::flattening() const {
  return state_->flattening;
}

// CF polar_stereographic -> PROJ, for files without a proj4 string:
//   straight_vertical_longitude_from_pole -> +lon_0   latitude_of_projection_origin (+-90) ->
//   +lat_0 standard_parallel -> +lat_ts, else scale_factor_at_projection_origin -> +k_0
//   false_easting/false_northing -> +x_0/+y_0 (default 0)
//   earth_radius -> +R, else semi_major_axis with semi_minor_axis (+b) or inverse_flattening (+rf)
//   -> +a; with no figure of the earth at all, +ellps=WGS84 (CF leaves it unspecified; the
//   reader's check against the file's own lon/lat catches a wrong guess).
Result<std::string> ProjStringFromGridMapping(const NcFile& file, int mapping_id) {
  const std::string name = file.VariableName(mapping_id);
  for (const char* attribute : {"proj4_string", "proj4"}) {
    if (auto proj4 = file.TextAttribute(mapping_id, attribute); proj4 && !proj4->empty()) {
      return *proj4;
    }
  }
  const std::string kind = file.TextAttribute(mapping_id, "grid_mapping_name").value_or("");
  if (kind != "polar_stereographic") {
    return FailedPrecondition(file.name() + ": grid mapping '" + name +
                              "' has no proj4_string, and its grid_mapping_name ('" + kind +
                              "') is not one translated from CF attributes (polar_stereographic)");
  }
  const auto number = [&](const char* attribute) {
    return file.NumberAttribute(mapping_id, attribute);
  };
  const auto lon_0 = number("straight_vertical_longitude_from_pole");
  const auto lat_0 = number("latitude_of_projection_origin");
  if (!lon_0 || !lat_0 || std::abs(*lat_0) != 90.0) {
    return FailedPrecondition(file.name() + ": polar_stereographic grid mapping '" + name +
                              "' needs straight_vertical_longitude_from_pole and "
                              "latitude_of_projection_origin = +-90");
  }
  std::string proj =
      "+proj=stere +lat_0=" + FormatNumber(*lat_0) + " +lon_0=" + FormatNumber(*lon_0);
  if (const auto lat_ts = number("standard_parallel")) {
    proj += " +lat_ts=" + FormatNumber(*lat_ts);
  } else if (const auto k_0 = number("scale_factor_at_projection_origin")) {
    proj += " +k_0=" + FormatNumber(*k_0);
  } else {
    return FailedPrecondition(file.name() + ": polar_stereographic grid mapping '" + name +
                              "' has neither standard_parallel nor "
                              "scale_factor_at_projection_origin");
  }
  proj += " +x_0=" + FormatNumber(number("false_easting").value_or(0.0)) +
          " +y_0=" + FormatNumber(number("false_northing").value_or(0.0));
  if (const auto radius = number("earth_radius")) {
    proj += " +R=" + FormatNumber(*radius);
  } else if (const auto a = number("semi_major_axis")) {
    proj += " +a=" + FormatNumber(*a);
    if (const auto b = number("semi_minor_axis")) {
      proj += " +b=" + FormatNumber(*b);
    } else if (const auto rf = number("inverse_flattening")) {
      proj += " +rf=" + FormatNumber(*rf);
    } else {
      proj += " +b=" + FormatNumber(*a);
    }
  } else {
    proj += " +ellps=WGS84";
  }
  return proj;
}

namespace {

// Metres per unit of a projection_x/y_coordinate variable.
std::optional<double> MetresPerUnit(const std::string& units) {
  if (units.empty() || units == "m" || units == "meter" || units == "meters" || units == "metre" ||
      units == "metres") {
    return 1.0;
  }
  if (units == "km" || units == "kilometer" || units == "kilometers" || units == "kilometre" ||
      units == "kilometres") {
    return 1000.0;
  }
  return std::nullopt;
}

Result<std::vector<double>> ReadProjectedAxisM(const NcFile& file, int varid) {
  const std::string units = file.TextAttribute(varid, "units").value_or("");
  const auto scale = MetresPerUnit(units);
  if (!scale) {
    return file.Error("projection coordinate '" + file.VariableName(varid) + "' has units '" +
                      units + "' (expected m or km)");
  }
  ASSIGN_OR_RETURN(auto values, file.ReadAxis(varid));
  for (double& v : values) v *= *scale;
  return values;
}

}  // namespace

Result<ProjectedGrid> ReadProjectedGrid(const NcFile& file, int mapping_id, int x_id, int y_id) {
  ASSIGN_OR_RETURN(auto definition, ProjStringFromGridMapping(file, mapping_id));
  auto projection = GridProjection::Create(definition);
  if (!projection.ok()) {
    return Status(projection.status().code(), file.name() + ": grid mapping '" +
                                                  file.VariableName(mapping_id) +
                                                  "': " + projection.status().message());
  }
  ASSIGN_OR_RETURN(auto x_m, ReadProjectedAxisM(file, x_id));
  ASSIGN_OR_RETURN(auto y_m, ReadProjectedAxisM(file, y_id));
  return ProjectedGrid{std::move(definition), std::move(projection).value(), std::move(x_m),
                       std::move(y_m)};
}

}  // namespace zermelo::core
