#include "core/formats/svg_map.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "core/common/format.h"
#include "core/common/status_macros.h"
#include "core/common/utc_time.h"
#include "core/formats/export_text.h"
#include "core/formats/svg_text.h"

namespace zermelo::core {
namespace {

using svg::AppendPx;

// Page layout, in px: room for the latitude labels on the left, the longitude labels under the
// map, and the legend below them.
constexpr double kPadLeft = 62.0;
constexpr double kPadRight = 18.0;
constexpr double kPadTop = 18.0;
constexpr double kTitleHeight = 30.0;
constexpr double kLabelBand = 26.0;
constexpr double kLegendHeight = 104.0;
constexpr double kSpreadLineHeight = 18.0;  // the ETA spread's line, when there is one
constexpr double kKeyWidth = 330.0;         // the legend's right column: symbols and speed scale
constexpr double kMaxAspect = 3.0;          // map height at most this times its width
constexpr double kMinSideRatio = 0.4;       // the default area's shorter side over its longer one

constexpr std::string_view kRouteColour = "#e4572e";
constexpr std::string_view kStartColour = "#1a9641";
constexpr std::string_view kGoalColour = "#1b1b1b";
constexpr std::string_view kLandColour = "#d9d0bd";
constexpr std::string_view kSeaColour = "#f6f9fb";
constexpr std::string_view kKeepOutColour = "#c0392b";
// Overlaid routes, after the plan's own kRouteColour: far from it and from each other.
constexpr std::array<std::string_view, kMaxOverlaidRoutes> kOverlaidColours = {
    "#2166ac", "#7b3294", "#1b7837", "#e08214", "#c51b7d", "#35978f", "#543005"};
constexpr double kRouteRowHeight = 18.0;

struct Layout {
  Box area;
  double map_x = 0.0;
  double map_y = 0.0;
  double map_w = 0.0;
  double map_h = 0.0;
  double scale = 1.0;  // px per planar unit
  double width = 0.0;
  double height = 0.0;
  double legend_y = 0.0;
  bool stacked = false;  // legend columns one above the other (narrow drawings)

  Vec2 ToPx(const Vec2& p) const {
    return {map_x + (p.x() - area.min.x()) * scale, map_y + (area.max.y() - p.y()) * scale};
  }
  Vec2 ToPlanar(const Vec2& px) const {
    return {area.min.x() + (px.x() - map_x) / scale, area.max.y() - (px.y() - map_y) / scale};
  }
};

void Attr(std::string& out, std::string_view name, double px) {
  out += ' ';
  out += name;
  out += "=\"";
  AppendPx(out, px);
  out += '"';
}

void AppendPoint(std::string& out, const Vec2& px) {
  AppendPx(out, px.x());
  out += ' ';
  AppendPx(out, px.y());
}

// <text> at (x, y) with extra attributes (anchor, size, weight) and escaped content.
void AppendText(std::string& out, double x, double y, std::string_view attributes,
                std::string_view text) {
  out += "<text";
  Attr(out, "x", x);
  Attr(out, "y", y);
  if (!attributes.empty()) {
    out += ' ';
    out += attributes;
  }
  out += '>';
  out += XmlEscape(text);
  out += "</text>\n";
}

bool Finite(const Vec2& p) {
  return std::isfinite(p.x()) && std::isfinite(p.y());
}

bool NonEmpty(const Box& b) {
  return Finite(b.min) && Finite(b.max) && b.max.x() > b.min.x() && b.max.y() > b.min.y();
}

Status ValidateInput(const SvgMapInput& input) {
  if (input.plan == nullptr) return InvalidArgument("plan: must not be null");
  if (input.field == nullptr) return InvalidArgument("field: must not be null");
  const Plan& plan = *input.plan;
  if (plan.waypoints.size() < 2) {
    return InvalidArgument("plan.waypoints: must hold at least 2 (got " +
                           std::to_string(plan.waypoints.size()) + ")");
  }
  for (std::size_t k = 0; k < plan.waypoints.size(); ++k) {
    if (!Finite(plan.waypoints[k].local) || !std::isfinite(plan.waypoints[k].time)) {
      return InvalidArgument("plan.waypoints[" + std::to_string(k) +
                             "]: local position and time must be finite");
    }
  }
  if (!std::isfinite(plan.depart_time) || !std::isfinite(plan.travel_time)) {
    return InvalidArgument("plan: depart_time and travel_time must be finite");
  }
  if (!std::isfinite(input.depth_m)) return InvalidArgument("depth_m: must be finite");
  if (input.time && !std::isfinite(*input.time)) return InvalidArgument("time: must be finite");
  if (input.area && !NonEmpty(*input.area)) {
    return InvalidArgument("area: must be finite with max above min on both axes");
  }
  if (input.overlaid.size() > kMaxOverlaidRoutes) {
    return InvalidArgument("overlaid: at most " + std::to_string(kMaxOverlaidRoutes) +
                           " routes (got " + std::to_string(input.overlaid.size()) + ")");
  }
  for (std::size_t r = 0; r < input.overlaid.size(); ++r) {
    const Plan* route = input.overlaid[r].plan;
    const std::string name = "overlaid[" + std::to_string(r) + "]";
    if (route == nullptr || route->waypoints.size() < 2) {
      return InvalidArgument(name + ": must be a route of at least 2 waypoints");
    }
    for (const PlanWaypoint& w : route->waypoints) {
      if (!Finite(w.local)) return InvalidArgument(name + ": local positions must be finite");
    }
  }
  return OkStatus();
}

// The plan's bounding box with a margin, not thinner than kMinSideRatio, clipped to the domain
// when the two overlap.
Box DefaultArea(const SvgMapInput& input, const Box& domain) {
  const Plan& plan = *input.plan;
  Box box{plan.waypoints.front().local, plan.waypoints.front().local};
  std::vector<const Plan*> routes{&plan};
  for (const OverlaidRoute& route : input.overlaid) routes.push_back(route.plan);
  for (const Plan* route : routes) {
    for (const PlanWaypoint& w : route->waypoints) {
      box.min = box.min.cwiseMin(w.local);
      box.max = box.max.cwiseMax(w.local);
    }
  }
  double longer = (box.max - box.min).maxCoeff();
  if (!(longer > 0.0)) {
    const double domain_side = NonEmpty(domain) ? (domain.max - domain.min).maxCoeff() : 0.0;
    longer = domain_side > 0.0 ? 0.1 * domain_side : 1.0;
  }
  const double margin = 0.12 * longer;
  box.min -= Vec2::Constant(margin);
  box.max += Vec2::Constant(margin);
  const Vec2 size = box.max - box.min;
  const double min_side = kMinSideRatio * size.maxCoeff();
  for (int axis = 0; axis < 2; ++axis) {
    const double grow = 0.5 * std::max(0.0, min_side - size[axis]);
    box.min[axis] -= grow;
    box.max[axis] += grow;
  }
  const Box clipped{box.min.cwiseMax(domain.min), box.max.cwiseMin(domain.max)};
  return NonEmpty(clipped) ? clipped : box;
}

// `route_rows`: legend rows of overlaid routes; `spread_line`: the legend has the ETA spread's
// line too.
Layout MakeLayout(const Box& area, const SvgMapOptions& options, std::size_t route_rows,
                  bool spread_line) {
  Layout layout;
  layout.area = area;
  layout.width = options.width_px;
  layout.map_x = kPadLeft;
  layout.map_y = kPadTop + (options.title.empty() ? 0.0 : kTitleHeight);
  const Vec2 size = area.max - area.min;
  layout.map_w = layout.width - kPadLeft - kPadRight;
  layout.scale = layout.map_w / size.x();
  if (size.y() * layout.scale > kMaxAspect * layout.map_w) {
    layout.scale = kMaxAspect * layout.map_w / size.y();
    layout.map_w = size.x() * layout.scale;
  }
  layout.map_h = size.y() * layout.scale;
  layout.legend_y = layout.map_y + layout.map_h + kLabelBand;
  layout.stacked = layout.width - kPadLeft - kPadRight < 2.0 * kKeyWidth;
  layout.height = layout.legend_y + kLegendHeight + (layout.stacked ? 74.0 : 0.0) +
                  (route_rows > 0 ? kRouteRowHeight * static_cast<double>(route_rows) + 8.0 : 0.0) +
                  (spread_line ? kSpreadLineHeight : 0.0);
  return layout;
}

// Each zone one path (even-odd, so holes stay open water): translucent red with a dashed outline,
// named by its <title>.
void AppendKeepOut(std::string& out, const Layout& layout, const std::vector<KeepOutZone>& zones) {
  out += R"(<g id="keep-out" fill=")";
  out += kKeepOutColour;
  out += R"(" fill-opacity="0.22" stroke=")";
  out += kKeepOutColour;
  out += R"(" stroke-width="1.4" stroke-dasharray="5 3" fill-rule="evenodd">)";
  out += '\n';
  for (const KeepOutZone& zone : zones) {
    out += R"(<path d=")";
    for (const ZonePolygon& polygon : zone.polygons) {
      for (const ZoneRing& ring : polygon.rings) {
        for (std::size_t k = 0; k < ring.size(); ++k) {
          out += k == 0 ? "M" : "L";
          AppendPoint(out, layout.ToPx(ring[k]));
        }
        out += "Z";
      }
    }
    out += R"("><title>)";
    out += XmlEscape(zone.name);
    out += "</title></path>\n";
  }
  out += "</g>\n";
}

// Land sampled at the centre of each cell, merged into runs along rows and runs repeated on the
// next row into taller rects.
void AppendLand(std::string& out, const Layout& layout, const ObstacleMap& land, int cell_px) {
  const double c = cell_px;
  const int nx = static_cast<int>(std::ceil(layout.map_w / c));
  const int ny = static_cast<int>(std::ceil(layout.map_h / c));
  struct Rect {
    int i0, i1, j0, j1;
  };
  struct Run {
    int i0, i1;
    std::size_t rect;
  };
  std::vector<Rect> rects;
  std::vector<Run> previous;
  std::vector<Run> current;
  for (int j = 0; j < ny; ++j) {
    current.clear();
    std::size_t p = 0;
    int i = 0;
    const auto blocked = [&](int ii) {
      const Vec2 px(layout.map_x + (ii + 0.5) * c, layout.map_y + (j + 0.5) * c);
      return land.PointBlocked(layout.ToPlanar(px));
    };
    while (i < nx) {
      if (!blocked(i)) {
        ++i;
        continue;
      }
      const int i0 = i;
      while (i < nx && blocked(i)) ++i;
      while (p < previous.size() && previous[p].i0 < i0) ++p;
      if (p < previous.size() && previous[p].i0 == i0 && previous[p].i1 == i) {
        rects[previous[p].rect].j1 = j + 1;
        current.push_back({i0, i, previous[p].rect});
      } else {
        rects.push_back({i0, i, j, j + 1});
        current.push_back({i0, i, rects.size() - 1});
      }
    }
    std::swap(previous, current);
  }
  out += R"(<g id="land" fill=")";
  out += kLandColour;
  out += "\" shape-rendering=\"crispEdges\">\n";
  for (const Rect& r : rects) {
    out += "<rect";
    Attr(out, "x", layout.map_x + r.i0 * c);
    Attr(out, "y", layout.map_y + r.j0 * c);
    Attr(out, "width", (r.i1 - r.i0) * c);
    Attr(out, "height", (r.j1 - r.j0) * c);
    out += "/>\n";
  }
  out += "</g>\n";
}

struct Arrow {
  Vec2 centre_px;
  Vec2 velocity;
  double speed = 0.0;
};

struct CurrentScale {
  double max_speed = 0.0;   // of the arrows drawn (0 when none)
  double longest_px = 0.0;  // the length of an arrow at max_speed
};

// Arrows at the centres of a grid of arrows_across cells along the longer side, over water and
// inside the field's domain, as long as the speed relative to the fastest.
CurrentScale AppendCurrents(std::string& out, const Layout& layout, const SvgMapInput& input,
                            double time, int arrows_across) {
  const double cell = std::max(layout.map_w, layout.map_h) / arrows_across;
  const int nx = std::max(1, static_cast<int>(std::lround(layout.map_w / cell)));
  const int ny = std::max(1, static_cast<int>(std::lround(layout.map_h / cell)));
  const double cw = layout.map_w / nx;
  const double ch = layout.map_h / ny;
  const Box domain = input.field->Domain();
  std::vector<Arrow> arrows;
  double max_speed = 0.0;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const Vec2 px(layout.map_x + (i + 0.5) * cw, layout.map_y + (j + 0.5) * ch);
      const Vec2 p = layout.ToPlanar(px);
      if (!domain.Contains(p) || (input.land != nullptr && input.land->PointBlocked(p))) continue;
      const Vec2 w = input.field->Velocity(p, input.depth_m, time);
      if (!Finite(w)) continue;
      arrows.push_back({px, w, w.norm()});
      max_speed = std::max(max_speed, w.norm());
    }
  }
  out +=
      "<g id=\"currents\" stroke=\"currentColor\" fill=\"currentColor\" stroke-width=\"1.3\" "
      "stroke-linecap=\"round\" stroke-linejoin=\"round\">\n";
  const double longest = 0.9 * std::min(cw, ch);
  for (const Arrow& a : arrows) {
    const double length = longest * a.speed / max_speed;
    if (!(length >= 1.5)) continue;  // slack water: no arrow rather than a dot of a head
    const Vec2 d = Vec2(a.velocity.x(), -a.velocity.y()) / a.speed;  // SVG's y points south
    const Vec2 tail = a.centre_px - 0.5 * length * d;
    const Vec2 tip = a.centre_px + 0.5 * length * d;
    const double head = std::clamp(0.35 * length, 1.5, 7.0);
    const Vec2 base = tip - head * d;
    const Vec2 side = Vec2(-d.y(), d.x()) * (0.5 * head);
    out += "<path color=\"";
    out += svg::SpeedColour(a.speed / max_speed);
    out += "\" d=\"M";
    AppendPoint(out, tail);
    out += 'L';
    AppendPoint(out, tip);
    out += 'M';
    AppendPoint(out, base + side);
    out += 'L';
    AppendPoint(out, tip);
    out += 'L';
    AppendPoint(out, base - side);
    out += "Z\"/>\n";
  }
  out += "</g>\n";
  return {max_speed, longest};
}

// "124.5°W", "48.25°N".
std::string DegreesLabel(double value_deg, int decimals, bool longitude) {
  const double lon_wrapped = longitude ? std::remainder(value_deg, 360.0) : value_deg;
  const char hemisphere =
      longitude ? (lon_wrapped < 0.0 ? 'W' : 'E') : (value_deg < 0.0 ? 'S' : 'N');
  const double magnitude = std::abs(lon_wrapped);
  const bool on_line = magnitude < 0.5 * std::pow(10.0, -decimals);
  std::string out = FormatFixed(magnitude, decimals) + "\u00b0";
  if (!on_line && !(longitude && std::abs(magnitude - 180.0) < 1e-9)) out += hemisphere;
  return out;
}

// Where the polyline `line` (px) crosses the horizontal y = level (axis 1) or the vertical
// x = level (axis 0): the other coordinate of the first crossing, or NaN.
double Crossing(const std::vector<Vec2>& line, int axis, double level) {
  for (std::size_t k = 0; k + 1 < line.size(); ++k) {
    const double a = line[k][axis] - level;
    const double b = line[k + 1][axis] - level;
    if ((a <= 0.0 && b >= 0.0) || (a >= 0.0 && b <= 0.0)) {
      const double t = a == b ? 0.0 : a / (a - b);
      return line[k][1 - axis] + t * (line[k + 1][1 - axis] - line[k][1 - axis]);
    }
  }
  return std::nan("");
}

void AppendPolyline(std::string& out, const std::vector<Vec2>& line_px,
                    std::string_view attributes = "") {
  out += "<polyline";
  out += attributes;
  out += " points=\"";
  for (std::size_t k = 0; k < line_px.size(); ++k) {
    if (k > 0) out += ' ';
    AppendPoint(out, line_px[k]);
  }
  out += "\"/>\n";
}

struct Labels {
  std::vector<std::pair<double, std::string>> bottom;  // px x, text
  std::vector<std::pair<double, std::string>> left;    // px y, text
};

// Meridians and parallels at a round step, as faint lines (in `lines`) with labels where they
// cross the map's bottom and left edges.
Labels AppendGraticule(std::string& lines, const Layout& layout, const LocalFrame& frame) {
  const double centre_lon = frame.centre().lon_deg;
  double lon_min = 1e9;
  double lon_max = -1e9;
  double lat_min = 1e9;
  double lat_max = -1e9;
  constexpr int kEdgeSamples = 32;
  const Vec2 size = layout.area.max - layout.area.min;
  for (int k = 0; k <= kEdgeSamples; ++k) {
    const double f = static_cast<double>(k) / kEdgeSamples;
    for (const Vec2& p : {Vec2(layout.area.min.x() + f * size.x(), layout.area.min.y()),
                          Vec2(layout.area.min.x() + f * size.x(), layout.area.max.y()),
                          Vec2(layout.area.min.x(), layout.area.min.y() + f * size.y()),
                          Vec2(layout.area.max.x(), layout.area.min.y() + f * size.y())}) {
      const LonLat ll = frame.ToGeographic(p);
      const double lon = centre_lon + std::remainder(ll.lon_deg - centre_lon, 360.0);
      lon_min = std::min(lon_min, lon);
      lon_max = std::max(lon_max, lon);
      lat_min = std::min(lat_min, ll.lat_deg);
      lat_max = std::max(lat_max, ll.lat_deg);
    }
  }
  const double lon_step = svg::NiceStepAbove((lon_max - lon_min) / 6.0);
  const double lat_step = svg::NiceStepAbove((lat_max - lat_min) / 6.0);
  const int lon_decimals = svg::DecimalsFor(lon_step);
  const int lat_decimals = svg::DecimalsFor(lat_step);
  const double bottom = layout.map_y + layout.map_h;
  constexpr int kLineSamples = 48;
  Labels labels;
  lines +=
      "<g id=\"graticule\" fill=\"none\" stroke=\"#7f98a8\" stroke-width=\"0.6\" "
      "stroke-opacity=\"0.55\">\n";
  // A meridian (lon held) or a parallel (lat held), sampled across the map: curved on it.
  const auto graticule_line = [&](double held, bool meridian) {
    std::vector<Vec2> line;
    line.reserve(kLineSamples + 1);
    for (int k = 0; k <= kLineSamples; ++k) {
      const LonLat point = meridian
                               ? LonLat{held, lat_min + (lat_max - lat_min) * k / kLineSamples}
                               : LonLat{lon_min + (lon_max - lon_min) * k / kLineSamples, held};
      line.push_back(layout.ToPx(frame.ToLocal(point)));
    }
    AppendPolyline(lines, line);
    return line;
  };
  for (auto n = static_cast<std::int64_t>(std::ceil(lon_min / lon_step));
       static_cast<double>(n) * lon_step <= lon_max; ++n) {
    const double lon = static_cast<double>(n) * lon_step;
    const std::vector<Vec2> line = graticule_line(lon, true);
    const double x = Crossing(line, 1, bottom);
    if (x >= layout.map_x && x <= layout.map_x + layout.map_w) {
      labels.bottom.emplace_back(x, DegreesLabel(lon, lon_decimals, true));
    }
  }
  for (auto n = static_cast<std::int64_t>(std::ceil(lat_min / lat_step));
       static_cast<double>(n) * lat_step <= lat_max; ++n) {
    const double lat = static_cast<double>(n) * lat_step;
    const std::vector<Vec2> line = graticule_line(lat, false);
    const double y = Crossing(line, 0, layout.map_x);
    if (y >= layout.map_y && y <= bottom) {
      labels.left.emplace_back(y, DegreesLabel(lat, lat_decimals, false));
    }
  }
  lines += "</g>\n";
  return labels;
}

// Without a frame: straight grid lines at round values of the planar frame (km for metres).
Labels AppendTicks(std::string& lines, const Layout& layout, bool metres) {
  const Vec2 size = layout.area.max - layout.area.min;
  const double unit = metres ? 1000.0 : 1.0;
  const double step = unit * svg::NiceStepAbove(size.maxCoeff() / unit / 7.0);
  const int decimals = svg::DecimalsFor(step / unit);
  Labels labels;
  lines += "<g id=\"graticule\" stroke=\"#7f98a8\" stroke-width=\"0.6\" stroke-opacity=\"0.55\">\n";
  for (int axis = 0; axis < 2; ++axis) {
    const double lo = layout.area.min[axis];
    const double hi = layout.area.max[axis];
    for (auto n = static_cast<std::int64_t>(std::ceil(lo / step));
         static_cast<double>(n) * step <= hi; ++n) {
      const double v = static_cast<double>(n) * step;
      const Vec2 a = layout.ToPx(axis == 0 ? Vec2(v, layout.area.min.y()) : Vec2(lo, v));
      const Vec2 b =
          layout.ToPx(axis == 0 ? Vec2(v, layout.area.max.y()) : Vec2(layout.area.max.x(), v));
      lines += "<line";
      Attr(lines, "x1", a.x());
      Attr(lines, "y1", a.y());
      Attr(lines, "x2", b.x());
      Attr(lines, "y2", b.y());
      lines += "/>\n";
      const std::string text = FormatFixed(std::abs(v) < 1e-9 * step ? 0.0 : v / unit, decimals);
      (axis == 0 ? labels.bottom : labels.left).emplace_back(axis == 0 ? a.x() : a.y(), text);
    }
  }
  lines += "</g>\n";
  return labels;
}

void AppendLabels(std::string& out, const Layout& layout, const Labels& labels) {
  out += "<g font-size=\"11\" fill=\"#44525c\">\n";
  for (const auto& [x, text] : labels.bottom) {
    AppendText(out, x, layout.map_y + layout.map_h + 15.0, "text-anchor=\"middle\"", text);
  }
  for (const auto& [y, text] : labels.left) {
    AppendText(out, layout.map_x - 5.0, y + 4.0, "text-anchor=\"end\"", text);
  }
  out += "</g>\n";
}

// "12.3 km", "850 m", or plain planar units.
std::string DistanceText(double d, bool metres) {
  if (!metres) return FormatFixed(d, 3);
  if (d >= 10e3) return FormatFixed(d / 1e3, 1) + " km";
  if (d >= 1e3) return FormatFixed(d / 1e3, 2) + " km";
  return FormatFixed(d, 0) + " m";
}

// "13 h 24 min", "2 d 3 h 10 min", "42 min 10 s"; plain time units when not geographic.
std::string DurationText(double t, bool seconds) {
  if (!seconds) return FormatFixed(t, 3);
  const auto total = static_cast<std::int64_t>(std::llround(t));
  const std::int64_t days = total / 86400;
  const std::int64_t hours = total % 86400 / 3600;
  const std::int64_t minutes = total % 3600 / 60;
  if (total < 3600) return std::to_string(minutes) + " min " + std::to_string(total % 60) + " s";
  std::string out = days > 0 ? std::to_string(days) + " d " : std::string();
  return out + std::to_string(hours) + " h " + std::to_string(minutes) + " min";
}

std::string TimeText(double t, bool geographic) {
  return geographic ? FormatRfc3339(t) : "t = " + FormatFixed(t, 3);
}

// A bar of a round length at the map's lower left, on a pale plate.
void AppendScaleBar(std::string& out, const Layout& layout, bool metres) {
  const double length = svg::NiceStepBelow(0.22 * layout.map_w / layout.scale);
  const double bar_px = length * layout.scale;
  const double x = layout.map_x + 12.0;
  const double y = layout.map_y + layout.map_h - 14.0;
  out += "<g id=\"scale-bar\">\n<rect fill=\"#ffffff\" fill-opacity=\"0.8\" rx=\"3\"";
  Attr(out, "x", x - 6.0);
  Attr(out, "y", y - 22.0);
  Attr(out, "width", bar_px + 12.0);
  out += " height=\"30\"/>\n<path fill=\"none\" stroke=\"#222\" stroke-width=\"1.5\" d=\"M";
  AppendPoint(out, {x, y - 5.0});
  out += 'L';
  AppendPoint(out, {x, y});
  out += 'L';
  AppendPoint(out, {x + bar_px, y});
  out += 'L';
  AppendPoint(out, {x + bar_px, y - 5.0});
  out += "\"/>\n";
  AppendText(
      out, x + 0.5 * bar_px, y - 9.0, R"(font-size="11" text-anchor="middle")",
      metres ? (length >= 1e3 ? FormatNumber(length / 1e3) + " km" : FormatNumber(length) + " m")
             : FormatNumber(length));
  out += "</g>\n";
}

void AppendNorthArrow(std::string& out, const Layout& layout) {
  const double x = layout.map_x + layout.map_w - 20.0;
  const double y = layout.map_y + 14.0;
  out += "<g id=\"north\">\n<path fill=\"#222\" d=\"M";
  AppendPoint(out, {x, y});
  out += 'L';
  AppendPoint(out, {x + 6.0, y + 16.0});
  out += 'L';
  AppendPoint(out, {x, y + 12.0});
  out += 'L';
  AppendPoint(out, {x - 6.0, y + 16.0});
  out += "Z\"/>\n";
  AppendText(out, x, y + 29.0, R"(font-size="11" font-weight="bold" text-anchor="middle")", "N");
  out += "</g>\n";
}

void AppendRoute(std::string& out, const Layout& layout, const Plan& plan) {
  std::vector<Vec2> route;
  route.reserve(plan.waypoints.size());
  for (const PlanWaypoint& w : plan.waypoints) route.push_back(layout.ToPx(w.local));
  const Vec2 start = route.front();
  const Vec2 goal = route.back();
  out += R"(<line id="straight" stroke="#3a3a3a" stroke-width="1.5" stroke-dasharray="7 5")";
  Attr(out, "x1", start.x());
  Attr(out, "y1", start.y());
  Attr(out, "x2", goal.x());
  Attr(out, "y2", goal.y());
  out +=
      "/>\n<g fill=\"none\" stroke-linejoin=\"round\" stroke-linecap=\"round\">\n"
      "<g stroke=\"#ffffff\" stroke-width=\"6.5\" stroke-opacity=\"0.85\">";
  AppendPolyline(out, route);
  out += "</g>\n<g id=\"route-line\" stroke=\"";
  out += kRouteColour;
  out += R"(" stroke-width="3">)";
  AppendPolyline(out, route, " id=\"route\"");
  out += "</g>\n</g>\n";

  out += R"(<g id="waypoints" fill="#ffffff" stroke=")";
  out += kRouteColour;
  out += "\" stroke-width=\"1.6\">\n";
  for (std::size_t k = 1; k + 1 < route.size(); ++k) {
    out += "<circle";
    Attr(out, "cx", route[k].x());
    Attr(out, "cy", route[k].y());
    out += plan.waypoints[k].is_goal ? " r=\"5\" stroke=\"#1b1b1b\" stroke-width=\"2.5\"/>\n"
                                     : " r=\"3.2\"/>\n";
  }
  out += "</g>\n<circle id=\"start\" r=\"7\" stroke=\"#ffffff\" stroke-width=\"2\" fill=\"";
  out += kStartColour;
  out += '"';
  Attr(out, "cx", start.x());
  Attr(out, "cy", start.y());
  out += "/>\n<circle id=\"goal\" r=\"7\" fill=\"#ffffff\" stroke-width=\"3.5\" stroke=\"";
  out += kGoalColour;
  out += '"';
  Attr(out, "cx", goal.x());
  Attr(out, "cy", goal.y());
  out += "/>\n<circle r=\"2.4\" fill=\"";
  out += kGoalColour;
  out += '"';
  Attr(out, "cx", goal.x());
  Attr(out, "cy", goal.y());
  out += "/>\n";
}

// The overlaid routes, each a polyline in its colour over a white casing, named by its <title>.
void AppendOverlaid(std::string& out, const Layout& layout, const SvgMapInput& input) {
  if (input.overlaid.empty()) return;
  out += "<g id=\"overlaid\" fill=\"none\" stroke-linejoin=\"round\" stroke-linecap=\"round\">\n";
  for (std::size_t r = 0; r < input.overlaid.size(); ++r) {
    std::vector<Vec2> line;
    for (const PlanWaypoint& w : input.overlaid[r].plan->waypoints) {
      line.push_back(layout.ToPx(w.local));
    }
    out += R"(<g stroke="#ffffff" stroke-width="5.5" stroke-opacity="0.8">)";
    AppendPolyline(out, line);
    out += "</g>\n<g stroke=\"";
    out += kOverlaidColours[r];
    out += R"(" stroke-width="2.5" stroke-dasharray="9 3">)";
    AppendPolyline(out, line, " id=\"route-" + std::to_string(r + 1) + "\"");
    out += "<title>" + XmlEscape(input.overlaid[r].label) + "</title></g>\n";
  }
  out += "</g>\n";
}

// "+13h24" since departure ("+2.41" in plain time units).
std::string ElapsedText(double t, bool seconds) {
  if (!seconds) return "+" + FormatFixed(t, 2);
  const auto minutes = static_cast<std::int64_t>(std::llround(t / 60.0));
  const std::int64_t m = minutes % 60;
  return "+" + std::to_string(minutes / 60) + "h" + (m < 10 ? "0" : "") + std::to_string(m);
}

// Time since departure beside the goal and beside waypoints at least kLabelSpacingPx apart along
// the map (and from the goal), so that labels do not pile up where the route turns often.
void AppendElapsedLabels(std::string& out, const Layout& layout, const Plan& plan) {
  constexpr double kLabelSpacingPx = 80.0;
  const Vec2 goal_px = layout.ToPx(plan.waypoints.back().local);
  std::vector<std::size_t> chosen;
  Vec2 last_px = layout.ToPx(plan.waypoints.front().local);
  for (std::size_t k = 1; k + 1 < plan.waypoints.size(); ++k) {
    const Vec2 px = layout.ToPx(plan.waypoints[k].local);
    if ((px - last_px).norm() >= kLabelSpacingPx && (px - goal_px).norm() >= kLabelSpacingPx) {
      chosen.push_back(k);
      last_px = px;
    }
  }
  chosen.push_back(plan.waypoints.size() - 1);
  std::string labels;
  const std::size_t last = plan.waypoints.size() - 1;
  for (const std::size_t k : chosen) {
    const Vec2 px = layout.ToPx(plan.waypoints[k].local);
    // Beside the route, not on it: along the normal of the route's direction here, on the side
    // to the right or above.
    const Vec2 along = layout.ToPx(plan.waypoints[std::min(k + 1, last)].local) -
                       layout.ToPx(plan.waypoints[k - 1].local);
    Vec2 normal = along.norm() > 0.0 ? Vec2(-along.y(), along.x()) / along.norm() : Vec2(0, -1);
    if (normal.x() - normal.y() < 0.0) normal = -normal;
    const double offset = k == last ? 13.0 : 9.0;
    const Vec2 at = px + offset * normal + Vec2(0.0, 4.0 * (1.0 - std::abs(normal.y())));
    const std::string_view anchor = normal.x() > 0.3    ? ""
                                    : normal.x() < -0.3 ? R"(text-anchor="end")"
                                                        : R"(text-anchor="middle")";
    AppendText(labels, at.x(), at.y() + (normal.y() > 0.3 ? 8.0 : 0.0), anchor,
               ElapsedText(plan.waypoints[k].time - plan.depart_time, plan.geographic));
  }
  // A white outline under each label keeps it readable over arrows and land.
  out += R"(<g font-size="11" font-weight="bold" stroke="#ffffff" stroke-width="3" )"
         R"(stroke-linejoin="round" fill="#ffffff" opacity="0.9">)"
         "\n";
  out += labels;
  out += R"(</g>)"
         "\n"
         R"(<g id="times" font-size="11" font-weight="bold" fill="#8a2f16">)"
         "\n";
  out += labels;
  out += "</g>\n";
}

// Symbols for route, straight line, start, goal and land, then the speed colour bar with an
// arrow as long as the fastest one drawn.
void AppendKey(std::string& out, double x, double y, const CurrentScale& currents, bool geographic,
               bool with_land) {
  const double max_speed = currents.max_speed;
  const double arrow_px = currents.longest_px;
  out += "<g id=\"key\" font-size=\"11.5\" fill=\"#222\">\n";
  // Row 1: route and straight line.
  out += R"(<path fill="none" stroke=")";
  out += kRouteColour;
  out += R"(" stroke-width="3" d="M)";
  AppendPoint(out, {x, y - 4.0});
  out += "h26\"/>\n";
  AppendText(out, x + 32.0, y, "", "route");
  out += R"(<path fill="none" stroke="#3a3a3a" stroke-width="1.5" stroke-dasharray="7 5" d="M)";
  AppendPoint(out, {x + 80.0, y - 4.0});
  out += "h26\"/>\n";
  AppendText(out, x + 112.0, y, "", "straight line");
  // Row 2: start, goal, land.
  const double y2 = y + 20.0;
  out += R"(<circle r="6" stroke="#ffffff" stroke-width="1.5" fill=")";
  out += kStartColour;
  out += '"';
  Attr(out, "cx", x + 6.0);
  Attr(out, "cy", y2 - 4.0);
  out += "/>\n";
  AppendText(out, x + 17.0, y2, "", "start");
  out += R"(<circle r="5.5" fill="#ffffff" stroke-width="3" stroke=")";
  out += kGoalColour;
  out += '"';
  Attr(out, "cx", x + 86.0);
  Attr(out, "cy", y2 - 4.0);
  out += "/>\n";
  AppendText(out, x + 97.0, y2, "", "goal");
  if (with_land) {
    out += R"(<rect width="16" height="11" stroke="#b9ae96" stroke-width="0.8" fill=")";
    out += kLandColour;
    out += '"';
    Attr(out, "x", x + 160.0);
    Attr(out, "y", y2 - 10.0);
    out += "/>\n";
    AppendText(out, x + 181.0, y2, "", "land");
  }
  // Row 3: the speed scale.
  const double y3 = y2 + 26.0;
  const double bar_w = 150.0;
  out += "<rect height=\"9\" fill=\"url(#speed-scale)\" stroke=\"#888\" stroke-width=\"0.5\"";
  Attr(out, "x", x);
  Attr(out, "y", y3 - 9.0);
  Attr(out, "width", bar_w);
  out += "/>\n";
  const std::string unit = geographic ? " m/s" : "";
  AppendText(out, x, y3 + 12.0, "font-size=\"10.5\"", "0");
  AppendText(out, x + bar_w, y3 + 12.0, R"(font-size="10.5" text-anchor="end")",
             FormatFixed(max_speed, 2) + unit);
  if (max_speed > 0.0 && arrow_px >= 1.5) {
    const double ax = x + bar_w + 14.0;
    const double head = std::clamp(0.35 * arrow_px, 1.5, 7.0);
    out += R"(<path stroke-width="1.3" stroke-linejoin="round" stroke=")";
    out += svg::SpeedColour(1.0);
    out += "\" fill=\"";
    out += svg::SpeedColour(1.0);
    out += "\" d=\"M";
    AppendPoint(out, {ax, y3 - 4.5});
    out += 'h';
    AppendPx(out, arrow_px);
    out += 'M';
    AppendPoint(out, {ax + arrow_px - head, y3 - 4.5 - 0.5 * head});
    out += 'L';
    AppendPoint(out, {ax + arrow_px, y3 - 4.5});
    out += 'L';
    AppendPoint(out, {ax + arrow_px - head, y3 - 4.5 + 0.5 * head});
    out += "Z\"/>\n";
    AppendText(out, ax + arrow_px + 6.0, y3, "font-size=\"10.5\"",
               "= " + FormatFixed(max_speed, 2) + unit);
  }
  AppendText(out, x, y3 + 26.0, R"(font-size="10.5" fill="#555")",
             geographic ? "current speed" : "current speed (field units)");
  out += "</g>\n";
}

void AppendLegend(std::string& out, const Layout& layout, const SvgMapInput& input, double time,
                  const CurrentScale& currents) {
  const Plan& plan = *input.plan;
  const bool geo = plan.geographic;
  const Vec2 start = plan.waypoints.front().local;
  const Vec2 goal = plan.waypoints.back().local;
  double over_ground = 0.0;
  for (std::size_t k = 0; k + 1 < plan.waypoints.size(); ++k) {
    over_ground += (plan.waypoints[k + 1].local - plan.waypoints[k].local).norm();
  }
  const double x = layout.map_x;
  const double y = layout.legend_y + 14.0;
  out += "<g id=\"legend\" fill=\"#222\" font-size=\"12.5\">\n";
  AppendText(out, x, y, R"(font-size="15" font-weight="bold")",
             "ETA " + TimeText(plan.arrival_time(), geo));
  double y_text = y;  // the lines below the ETA move down by the spread's line
  if (!input.eta_spread.empty()) {
    y_text += kSpreadLineHeight;
    out += "<g id=\"eta-spread\">";
    AppendText(out, x, y_text, R"(font-size="12.5" fill="#1a4f8a")", input.eta_spread);
    out += "</g>\n";
  }
  AppendText(out, x, y_text + 20.0, "",
             "Depart " + TimeText(plan.depart_time, geo) + "  \u00b7  travel time " +
                 DurationText(plan.travel_time, geo));
  AppendText(out, x, y_text + 38.0, "",
             "Straight line " + DistanceText((goal - start).norm(), geo) + "  \u00b7  route " +
                 DistanceText(over_ground, geo) + " over ground  \u00b7  " +
                 (geo ? FormatFixed(plan.speed, 2) + " m/s" : "speed " + FormatNumber(plan.speed)) +
                 " through the water");
  std::string current = "Current: " + (plan.field.empty() ? std::string("field") : plan.field);
  if (geo) current += " at " + FormatNumber(input.depth_m) + " m";
  current += ", " + TimeText(time, geo);
  AppendText(out, x, y_text + 56.0, R"(font-size="11.5" fill="#555")", current);
  if (!plan.warnings.empty()) {
    AppendText(out, x, y_text + 72.0, R"(font-size="11" fill="#a33")", "Note: " + plan.warnings[0]);
  }
  out += "</g>\n";
  const double key_x = layout.stacked ? x : layout.map_x + layout.map_w - kKeyWidth + 40.0;
  const double key_y = layout.stacked ? y + 92.0 : y;
  AppendKey(out, key_x, key_y, currents, geo, input.land != nullptr);
}

// With overlaid routes: a row per route under the legend, its colour, label, ETA and travel time.
void AppendRouteRows(std::string& out, const Layout& layout, const SvgMapInput& input) {
  if (input.overlaid.empty()) return;
  const bool geo = input.plan->geographic;
  double y = layout.height - kRouteRowHeight * static_cast<double>(input.overlaid.size() + 1);
  out += "<g id=\"routes\" fill=\"#222\" font-size=\"12\">\n";
  for (std::size_t r = 0; r <= input.overlaid.size(); ++r) {
    const Plan& route = r == 0 ? *input.plan : *input.overlaid[r - 1].plan;
    const std::string& label = r == 0 ? input.plan_label : input.overlaid[r - 1].label;
    out += R"(<path fill="none" stroke-width="3" stroke=")";
    out += r == 0 ? kRouteColour : kOverlaidColours[r - 1];
    out += r == 0 ? R"(")" : R"(" stroke-dasharray="9 3")";
    out += " d=\"M";
    AppendPoint(out, {layout.map_x, y - 4.0});
    out += "h30\"/>\n";
    AppendText(out, layout.map_x + 38.0, y, "",
               (label.empty() ? std::string("route") : label) + ": ETA " +
                   TimeText(route.arrival_time(), geo) + "  \u00b7  travel time " +
                   DurationText(route.travel_time, geo));
    y += kRouteRowHeight;
  }
  out += "</g>\n";
}

void AppendDefs(std::string& out, const Layout& layout) {
  out += "<defs>\n<clipPath id=\"map-clip\"><rect";
  Attr(out, "x", layout.map_x);
  Attr(out, "y", layout.map_y);
  Attr(out, "width", layout.map_w);
  Attr(out, "height", layout.map_h);
  out += "/></clipPath>\n<linearGradient id=\"speed-scale\">";
  for (int k = 0; k <= 5; ++k) {
    out += "<stop offset=\"" + FormatFixed(k / 5.0, 1) + "\" stop-color=\"" +
           svg::SpeedColour(k / 5.0) + "\"/>";
  }
  out += "</linearGradient>\n</defs>\n";
}

}  // namespace

Status SvgMapOptions::Validate() const {
  if (width_px < 320 || width_px > 8000) {
    return InvalidArgument("width_px: must be within [320, 8000] (got " + std::to_string(width_px) +
                           ")");
  }
  if (arrows_across < 2 || arrows_across > 200) {
    return InvalidArgument("arrows_across: must be within [2, 200] (got " +
                           std::to_string(arrows_across) + ")");
  }
  if (land_cell_px < 1 || land_cell_px > 64) {
    return InvalidArgument("land_cell_px: must be within [1, 64] (got " +
                           std::to_string(land_cell_px) + ")");
  }
  return OkStatus();
}

Result<std::string> RenderSvgMap(const SvgMapInput& input, const SvgMapOptions& options) {
  RETURN_IF_ERROR(options.Validate());
  RETURN_IF_ERROR(ValidateInput(input));
  const Plan& plan = *input.plan;
  const double time = input.time.value_or(plan.depart_time);
  const Layout layout =
      MakeLayout(input.area ? *input.area : DefaultArea(input, input.field->Domain()), options,
                 input.overlaid.empty() ? 0 : input.overlaid.size() + 1, !input.eta_spread.empty());

  std::string out;
  out.reserve(1 << 16);
  out +=
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
      "version=\"1.1\"";
  Attr(out, "width", layout.width);
  Attr(out, "height", std::ceil(layout.height));
  out += " viewBox=\"0 0 ";
  AppendPoint(out, {layout.width, std::ceil(layout.height)});
  out += "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n";
  AppendDefs(out, layout);
  out += "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  if (!options.title.empty()) {
    AppendText(out, layout.map_x, kPadTop + 16.0, R"(font-size="17" font-weight="bold")",
               options.title);
  }
  out += R"(<rect id="sea" fill=")";
  out += kSeaColour;
  out += '"';
  Attr(out, "x", layout.map_x);
  Attr(out, "y", layout.map_y);
  Attr(out, "width", layout.map_w);
  Attr(out, "height", layout.map_h);
  out += "/>\n<g clip-path=\"url(#map-clip)\">\n";
  if (input.land != nullptr) AppendLand(out, layout, *input.land, options.land_cell_px);
  if (input.keep_out != nullptr) AppendKeepOut(out, layout, *input.keep_out);
  const Labels labels = input.frame != nullptr ? AppendGraticule(out, layout, *input.frame)
                                               : AppendTicks(out, layout, plan.geographic);
  const CurrentScale currents = AppendCurrents(out, layout, input, time, options.arrows_across);
  AppendRoute(out, layout, plan);
  AppendOverlaid(out, layout, input);
  AppendElapsedLabels(out, layout, plan);
  out += "</g>\n<rect id=\"frame\" fill=\"none\" stroke=\"#5b6770\" stroke-width=\"1\"";
  Attr(out, "x", layout.map_x);
  Attr(out, "y", layout.map_y);
  Attr(out, "width", layout.map_w);
  Attr(out, "height", layout.map_h);
  out += "/>\n";
  AppendLabels(out, layout, labels);
  AppendScaleBar(out, layout, plan.geographic);
  AppendNorthArrow(out, layout);
  AppendLegend(out, layout, input, time, currents);
  AppendRouteRows(out, layout, input);
  out += "</svg>\n";
  return out;
}

}  // namespace zermelo::core
