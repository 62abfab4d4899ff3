// RenderSvgMap: the document parses as XML (libxml2), and what it draws is where the inputs say:
// arrows along the current with north up, the route and markers on the plan's points (mapped back
// through the frame rect), land over the obstacles, the ETA in the legend.
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <libxml/parser.h>
#include <libxml/tree.h>
#include <libxml/xpath.h>
#include <libxml/xpathInternals.h>

#include "core/common/utc_time.h"
#include "core/field/analytic_fields.h"
#include "core/formats/svg_map.h"
#include "core/graph/grid_graph.h"
#include "core/graph/obstacles.h"
#include "tests/core/search_test_util.h"
#include "tests/support/jet_cases.h"

namespace zermelo::core {
namespace {

struct DocDeleter {
  void operator()(xmlDoc* doc) const { xmlFreeDoc(doc); }
};
using XmlDocPtr = std::unique_ptr<xmlDoc, DocDeleter>;

const xmlChar* Xml(const char* text) {
  return reinterpret_cast<const xmlChar*>(text);
}

XmlDocPtr ParseXml(const std::string& text) {
  return XmlDocPtr(xmlReadMemory(text.data(), static_cast<int>(text.size()), "map.svg", nullptr,
                                 XML_PARSE_NONET));
}

// The elements an XPath expression selects (prefix "s" is the SVG namespace).
std::vector<xmlNode*> Select(xmlDoc* doc, const std::string& xpath) {
  std::vector<xmlNode*> nodes;
  xmlXPathContext* context = xmlXPathNewContext(doc);
  xmlXPathRegisterNs(context, Xml("s"), Xml("http://www.w3.org/2000/svg"));
  xmlXPathObject* found = xmlXPathEvalExpression(Xml(xpath.c_str()), context);
  if (found != nullptr && found->nodesetval != nullptr) {
    for (int k = 0; k < found->nodesetval->nodeNr; ++k) {
      nodes.push_back(found->nodesetval->nodeTab[k]);
    }
  }
  xmlXPathFreeObject(found);
  xmlXPathFreeContext(context);
  return nodes;
}

std::string Attribute(xmlNode* node, const char* name) {
  xmlChar* value = xmlGetProp(node, Xml(name));
  std::string out = value != nullptr ? reinterpret_cast<const char*>(value) : "";
  xmlFree(value);
  return out;
}

double Number(xmlNode* node, const char* name) {
  return std::stod(Attribute(node, name));
}

std::string Content(xmlNode* node) {
  xmlChar* value = xmlNodeGetContent(node);
  std::string out = value != nullptr ? reinterpret_cast<const char*>(value) : "";
  xmlFree(value);
  return out;
}

// The drawn area's rect and the area it shows: px -> planar, read from the document alone.
struct Frame {
  double x = 0.0;
  double y = 0.0;
  double width = 1.0;
  double height = 1.0;
  Box area;
  Vec2 ToPlanar(double px, double py) const {
    return {area.min.x() + (px - x) / width * (area.max.x() - area.min.x()),
            area.max.y() - (py - y) / height * (area.max.y() - area.min.y())};
  }
  double UnitsPerPx() const { return (area.max.x() - area.min.x()) / width; }
};

Frame ReadFrame(xmlDoc* doc, const Box& area) {
  const std::vector<xmlNode*> frame = Select(doc, "//s:rect[@id='frame']");
  EXPECT_EQ(frame.size(), 1U);
  if (frame.empty()) return {0, 0, 1, 1, area};
  return {Number(frame[0], "x"), Number(frame[0], "y"), Number(frame[0], "width"),
          Number(frame[0], "height"), area};
}

std::vector<Vec2> ParsePoints(const std::string& points) {
  std::vector<Vec2> out;
  std::istringstream in(points);
  double x = 0.0;
  double y = 0.0;
  while (in >> x >> y) out.emplace_back(x, y);
  return out;
}

struct ArrowPx {
  Vec2 tail, tip;
};

std::vector<ArrowPx> ReadArrows(xmlDoc* doc) {
  std::vector<ArrowPx> arrows;
  for (xmlNode* path : Select(doc, "//s:g[@id='currents']/s:path")) {
    ArrowPx a;
    const std::string d = Attribute(path, "d");
    // NOLINTNEXTLINE(cert-err34-c): a failed parse is caught by the count check
    const int read = std::sscanf(d.c_str(), "M%lf %lfL%lf %lf", &a.tail.x(), &a.tail.y(),
                                 &a.tip.x(), &a.tip.y());
    EXPECT_EQ(read, 4) << d;
    arrows.push_back(a);
  }
  return arrows;
}

// A geographic plan in local metres: start, one turn, goal.
Plan ThreePointPlan() {
  Plan plan;
  plan.geographic = true;
  plan.field = "uniform";
  plan.speed = 0.3;
  plan.depart_time = 1730160000.0;  // 2024-10-29T00:00:00Z
  const std::vector<Vec2> points = {{2000.0, 3000.0}, {9000.0, 14000.0}, {32000.0, 43000.0}};
  const std::vector<double> times = {0.0, 20000.0, 48250.25};
  for (std::size_t k = 0; k < points.size(); ++k) {
    PlanWaypoint w;
    w.local = points[k];
    w.lon_lat = {points[k].x(), points[k].y()};
    w.time = plan.depart_time + times[k];
    w.is_goal = k + 1 == points.size();
    plan.waypoints.push_back(w);
  }
  plan.travel_time = times.back();
  return plan;
}

SvgMapInput Input(const Plan& plan, const CurrentField* field, const ObstacleMap* land = nullptr) {
  SvgMapInput input;
  input.plan = &plan;
  input.field = field;
  input.land = land;
  return input;
}

const Box kMetreDomain{Vec2(-10000.0, -10000.0), Vec2(60000.0, 60000.0)};

TEST(SvgMapTest, IsWellFormedXmlWithAnEscapedTitle) {
  const Plan plan = ThreePointPlan();
  const UniformCurrent field(Vec2(0.2, 0.1), kMetreDomain);
  const DiscObstacles land({{Vec2(20000.0, 10000.0), 4000.0}});
  SvgMapOptions options;
  options.title = "R&D <glider> \"one\" 'two'\x01";
  const Result<std::string> svg = RenderSvgMap(Input(plan, &field, &land), options);
  ASSERT_TRUE(svg.ok()) << svg.status().ToString();
  const XmlDocPtr doc = ParseXml(*svg);
  ASSERT_NE(doc, nullptr);
  const xmlNode* root = xmlDocGetRootElement(doc.get());
  EXPECT_STREQ(reinterpret_cast<const char*>(root->name), "svg");
  const std::vector<xmlNode*> texts = Select(doc.get(), "/s:svg/s:text");
  ASSERT_FALSE(texts.empty());
  EXPECT_EQ(Content(texts.front()), "R&D <glider> \"one\" 'two'?");
  for (const char* id :
       {"route", "start", "goal", "straight", "land", "currents", "legend", "scale-bar", "frame"}) {
    EXPECT_EQ(Select(doc.get(), std::string("//*[@id='") + id + "']").size(), 1U) << id;
  }
}

TEST(SvgMapTest, ArrowsPointWithAUniformCurrentNorthUp) {
  const Plan plan = ThreePointPlan();
  // North-east by north: an upside-down map would show the arrows pointing south.
  const Vec2 w(0.15, 0.35);
  const UniformCurrent field(w, kMetreDomain);
  SvgMapOptions options;
  options.arrows_across = 20;
  const Result<std::string> svg = RenderSvgMap(Input(plan, &field), options);
  ASSERT_TRUE(svg.ok()) << svg.status().ToString();
  const XmlDocPtr doc = ParseXml(*svg);
  ASSERT_NE(doc, nullptr);
  const std::vector<ArrowPx> arrows = ReadArrows(doc.get());
  EXPECT_GE(arrows.size(), 20U * 8U);  // the shorter side is at least 0.4 of the longer
  const double expected = std::atan2(w.y(), w.x());
  for (const ArrowPx& a : arrows) {
    const Vec2 d = a.tip - a.tail;
    ASSERT_LT(d.y(), 0.0) << "the tip must be above the tail: north is up";
    const double angle = std::atan2(-d.y(), d.x());
    EXPECT_NEAR(angle, expected, 1.0 * std::numbers::pi / 180.0);
  }
}

TEST(SvgMapTest, RouteAndMarkersMapBackToThePlan) {
  const Plan plan = ThreePointPlan();
  const UniformCurrent field(Vec2(0.2, 0.0), kMetreDomain);
  SvgMapInput input = Input(plan, &field);
  input.area = Box{Vec2(-1000.0, 0.0), Vec2(40000.0, 50000.0)};
  const Result<std::string> svg = RenderSvgMap(input, {});
  ASSERT_TRUE(svg.ok()) << svg.status().ToString();
  const XmlDocPtr doc = ParseXml(*svg);
  ASSERT_NE(doc, nullptr);
  const Frame frame = ReadFrame(doc.get(), *input.area);
  // One scale for both axes: the frame has the area's aspect ratio.
  EXPECT_NEAR(frame.width / frame.height, 41000.0 / 50000.0, 0.2 / frame.height);
  const std::vector<xmlNode*> route = Select(doc.get(), "//s:polyline[@id='route']");
  ASSERT_EQ(route.size(), 1U);
  const std::vector<Vec2> points = ParsePoints(Attribute(route[0], "points"));
  ASSERT_EQ(points.size(), plan.waypoints.size());
  const double tolerance = 0.06 * frame.UnitsPerPx();  // coordinates are rounded to 0.1 px
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Vec2 p = frame.ToPlanar(points[k].x(), points[k].y());
    EXPECT_NEAR(p.x(), plan.waypoints[k].local.x(), tolerance) << k;
    EXPECT_NEAR(p.y(), plan.waypoints[k].local.y(), tolerance) << k;
  }
  for (const auto& [id, expected] : {std::pair{"start", plan.waypoints.front().local},
                                     std::pair{"goal", plan.waypoints.back().local}}) {
    const std::vector<xmlNode*> marker = Select(doc.get(), std::string("//*[@id='") + id + "']");
    ASSERT_EQ(marker.size(), 1U);
    const Vec2 p = frame.ToPlanar(Number(marker[0], "cx"), Number(marker[0], "cy"));
    EXPECT_NEAR(p.x(), expected.x(), tolerance) << id;
    EXPECT_NEAR(p.y(), expected.y(), tolerance) << id;
  }
}

// Overlaid routes (a comparison of models): each its own polyline on its own points, in a colour
// of its own, every route a legend row with its label and ETA, and the default area holds them all.
TEST(SvgMapTest, OverlaidRoutesMapBackWithALegendRowEach) {
  const Plan plan = ThreePointPlan();
  Plan other = plan;
  other.waypoints[1].local = Vec2(25000.0, 8000.0);
  other.waypoints[1].time = plan.depart_time + 30000.0;
  other.waypoints[2].time = plan.depart_time + 60000.0;
  other.travel_time = 60000.0;
  const UniformCurrent field(Vec2(0.2, 0.0), kMetreDomain);
  SvgMapInput input = Input(plan, &field);
  input.plan_label = "model <A>";
  input.overlaid = {{&other, "model B"}};
  const Result<std::string> svg = RenderSvgMap(input, {});
  ASSERT_TRUE(svg.ok()) << svg.status().ToString();
  const XmlDocPtr doc = ParseXml(*svg);
  ASSERT_NE(doc, nullptr);
  const std::vector<xmlNode*> frame_rect = Select(doc.get(), "//s:rect[@id='frame']");
  ASSERT_EQ(frame_rect.size(), 1U);
  const std::vector<xmlNode*> line =
      Select(doc.get(), "//s:g[@id='overlaid']//s:polyline[@id='route-1']");
  ASSERT_EQ(line.size(), 1U);
  const std::vector<Vec2> points = ParsePoints(Attribute(line[0], "points"));
  const std::vector<Vec2> own =
      ParsePoints(Attribute(Select(doc.get(), "//s:polyline[@id='route']")[0], "points"));
  ASSERT_EQ(points.size(), other.waypoints.size());
  // The same px mapping for both routes: their shared start and goal coincide, the turn differs
  // as the planar points do (one scale for both axes).
  EXPECT_EQ(points.front(), own.front());
  EXPECT_EQ(points.back(), own.back());
  const Vec2 turn_px = points[1] - own[1];
  const Vec2 turn_m = other.waypoints[1].local - plan.waypoints[1].local;
  EXPECT_NEAR(turn_px.x() / turn_m.x(), -turn_px.y() / turn_m.y(), 1e-3);
  // Inside the drawn area, though outside the plan's own box.
  EXPECT_GE(points[1].x(), Number(frame_rect[0], "x"));
  EXPECT_LE(points[1].y(), Number(frame_rect[0], "y") + Number(frame_rect[0], "height"));
  const std::string colour = Attribute(line[0]->parent, "stroke");
  EXPECT_FALSE(colour.empty());
  EXPECT_NE(colour, Attribute(Select(doc.get(), "//s:g[@id='route-line']")[0], "stroke"));
  const std::vector<xmlNode*> rows = Select(doc.get(), "//s:g[@id='routes']/s:text");
  ASSERT_EQ(rows.size(), 2U);
  EXPECT_EQ(Content(rows[0]).rfind("model <A>: ETA " + FormatRfc3339(plan.arrival_time()), 0), 0U)
      << Content(rows[0]);
  EXPECT_EQ(Content(rows[1]).rfind("model B: ETA " + FormatRfc3339(other.arrival_time()), 0), 0U)
      << Content(rows[1]);

  input.overlaid.assign(kMaxOverlaidRoutes + 1, {&other, "x"});
  EXPECT_EQ(RenderSvgMap(input, {}).status().message().rfind("overlaid: at most", 0), 0U);
}

TEST(SvgMapTest, LandCoversTheDiscAndNothingFarFromIt) {
  const Plan plan = ThreePointPlan();
  const UniformCurrent field(Vec2(0.2, 0.1), kMetreDomain);
  const Disc disc{Vec2(22000.0, 20000.0), 3000.0};
  const DiscObstacles land({disc});
  SvgMapInput input = Input(plan, &field, &land);
  input.area = Box{Vec2(0.0, 0.0), Vec2(45000.0, 45000.0)};
  SvgMapOptions options;
  options.land_cell_px = 3;
  const Result<std::string> svg = RenderSvgMap(input, options);
  ASSERT_TRUE(svg.ok()) << svg.status().ToString();
  const XmlDocPtr doc = ParseXml(*svg);
  ASSERT_NE(doc, nullptr);
  const Frame frame = ReadFrame(doc.get(), *input.area);
  const std::vector<xmlNode*> rects = Select(doc.get(), "//s:g[@id='land']/s:rect");
  ASSERT_FALSE(rects.empty());
  bool covers_centre = false;
  double area_px2 = 0.0;
  const double cell_diagonal = std::sqrt(2.0) * options.land_cell_px * frame.UnitsPerPx();
  for (xmlNode* rect : rects) {
    const double x = Number(rect, "x");
    const double y = Number(rect, "y");
    const double w = Number(rect, "width");
    const double h = Number(rect, "height");
    area_px2 += w * h;
    const Vec2 a = frame.ToPlanar(x, y + h);  // south-west corner
    const Vec2 b = frame.ToPlanar(x + w, y);  // north-east corner
    covers_centre = covers_centre || Box{a, b}.Contains(disc.centre);
    for (const Vec2& corner : {a, b, Vec2(a.x(), b.y()), Vec2(b.x(), a.y())}) {
      EXPECT_LT((corner - disc.centre).norm(), disc.radius + cell_diagonal);
    }
  }
  EXPECT_TRUE(covers_centre);
  // The rects' total area is the disc's, to the staircase of its edge.
  const double disc_px2 = std::numbers::pi * std::pow(disc.radius / frame.UnitsPerPx(), 2);
  EXPECT_NEAR(area_px2, disc_px2, 0.1 * disc_px2);
  // No current arrow is drawn on land.
  for (const ArrowPx& arrow : ReadArrows(doc.get())) {
    const Vec2 mid = 0.5 * (arrow.tail + arrow.tip);
    EXPECT_GT((frame.ToPlanar(mid.x(), mid.y()) - disc.centre).norm(), disc.radius);
  }
}

TEST(SvgMapTest, LegendGivesTheEtaDepartureAndStraightDistance) {
  const Plan plan = ThreePointPlan();
  const UniformCurrent field(Vec2(0.2, 0.1), kMetreDomain);
  const Result<std::string> svg = RenderSvgMap(Input(plan, &field), {});
  ASSERT_TRUE(svg.ok()) << svg.status().ToString();
  const XmlDocPtr doc = ParseXml(*svg);
  ASSERT_NE(doc, nullptr);
  const std::vector<xmlNode*> legend = Select(doc.get(), "//s:g[@id='legend']");
  ASSERT_EQ(legend.size(), 1U);
  const std::string text = Content(legend[0]);
  EXPECT_NE(text.find("ETA " + FormatRfc3339(plan.arrival_time())), std::string::npos) << text;
  EXPECT_NE(text.find("2024-10-29T13:24:10.250Z"), std::string::npos) << text;
  EXPECT_NE(text.find("Depart 2024-10-29T00:00:00Z"), std::string::npos) << text;
  const double straight_km =
      (plan.waypoints.back().local - plan.waypoints.front().local).norm() / 1000.0;
  std::array<char, 48> expected{};
  std::snprintf(expected.data(), expected.size(), "Straight line %.1f km", straight_km);
  EXPECT_NE(text.find(expected.data()), std::string::npos) << text;
  EXPECT_NE(text.find("13 h 24 min"), std::string::npos) << text;

  // Elapsed times beside the waypoints: 20000 s is 5 h 33 min, 48250.25 s 13 h 24 min.
  const std::vector<xmlNode*> times = Select(doc.get(), "//s:g[@id='times']/s:text");
  ASSERT_FALSE(times.empty());
  EXPECT_EQ(Content(times.back()), "+13h24");
  for (xmlNode* label : times) {
    const std::string t = Content(label);
    EXPECT_TRUE(t == "+5h33" || t == "+13h24") << t;
  }
}

TEST(SvgMapTest, RejectsBadOptionsAndInputsNamingTheField) {
  const Plan plan = ThreePointPlan();
  const UniformCurrent field(Vec2(0.2, 0.1), kMetreDomain);
  const auto expect_invalid = [](const Status& s, const std::string& field_name) {
    EXPECT_EQ(s.code(), StatusCode::kInvalidArgument) << s.ToString();
    EXPECT_EQ(s.message().rfind(field_name + ":", 0), 0U) << s.message();
  };
  SvgMapOptions options;
  EXPECT_TRUE(options.Validate().ok());
  options.width_px = 100;
  expect_invalid(options.Validate(), "width_px");
  expect_invalid(RenderSvgMap(Input(plan, &field), options).status(), "width_px");
  options = {};
  options.arrows_across = 1;
  expect_invalid(options.Validate(), "arrows_across");
  options = {};
  options.land_cell_px = 0;
  expect_invalid(options.Validate(), "land_cell_px");

  SvgMapInput no_plan = Input(plan, &field);
  no_plan.plan = nullptr;
  expect_invalid(RenderSvgMap(no_plan, {}).status(), "plan");
  expect_invalid(RenderSvgMap(Input(plan, nullptr), {}).status(), "field");
  Plan one = plan;
  one.waypoints.resize(1);
  expect_invalid(RenderSvgMap(Input(one, &field), {}).status(), "plan.waypoints");
  SvgMapInput input = Input(plan, &field);
  input.area = Box{Vec2(0.0, 0.0), Vec2(0.0, 10.0)};
  expect_invalid(RenderSvgMap(input, {}).status(), "area");
  input.area.reset();
  input.time = std::nan("");
  expect_invalid(RenderSvgMap(input, {}).status(), "time");
}

// The jet's P1 plan, as the benchmark's search finds it: arrows follow the field where they stand
// and the default area keeps the route inside the map. With ZERMELO_SVG_OUT set, the
// map is written there to look at.
TEST(SvgMapTest, JetPlanArrowsFollowTheFieldAndRouteStaysInDomain) {
  const MeanderingJet field;
  const GridGraph graph = *GridGraph::Create(field.Domain(), 0.4, 3);
  const test_support::JetCase& p1 = test_support::kJetP1;
  test_util::Mission mission{&field, &graph, nullptr, p1.start, p1.goal, p1.depart_time, 0.5};
  const SearchResult result = test_util::RunSearch(mission, SearchMethod::kZAStarTve);
  ASSERT_EQ(result.outcome, SearchOutcome::kReached);
  Plan plan;
  plan.geographic = false;
  plan.field = "meandering jet (P1)";
  plan.speed = mission.speed;
  plan.depart_time = mission.depart;
  plan.travel_time = result.travel_time;
  for (const PathPoint& p : result.path) {
    plan.waypoints.push_back({{p.position.x(), p.position.y()}, p.position, p.time, false});
  }
  plan.waypoints.back().is_goal = true;

  SvgMapOptions options;
  options.title = "Meandering jet, case P1";
  const Result<std::string> svg = RenderSvgMap(Input(plan, &field), options);
  ASSERT_TRUE(svg.ok()) << svg.status().ToString();
  // NOLINTNEXTLINE(concurrency-mt-unsafe): read once, before any thread starts
  if (const char* out = std::getenv("ZERMELO_SVG_OUT")) std::ofstream(out) << *svg;
  const XmlDocPtr doc = ParseXml(*svg);
  ASSERT_NE(doc, nullptr);
  const std::vector<xmlNode*> frame_rect = Select(doc.get(), "//s:rect[@id='frame']");
  const std::vector<xmlNode*> route = Select(doc.get(), "//s:polyline[@id='route']");
  ASSERT_EQ(frame_rect.size(), 1U);
  ASSERT_EQ(route.size(), 1U);
  const double x0 = Number(frame_rect[0], "x");
  const double y0 = Number(frame_rect[0], "y");
  for (const Vec2& px : ParsePoints(Attribute(route[0], "points"))) {
    EXPECT_GE(px.x(), x0);
    EXPECT_LE(px.x(), x0 + Number(frame_rect[0], "width"));
    EXPECT_GE(px.y(), y0);
    EXPECT_LE(px.y(), y0 + Number(frame_rect[0], "height"));
  }

  // Over the whole domain, so that the arrows' positions map back through a known area.
  SvgMapInput whole = Input(plan, &field);
  whole.area = field.Domain();
  const Result<std::string> domain_svg = RenderSvgMap(whole, options);
  ASSERT_TRUE(domain_svg.ok()) << domain_svg.status().ToString();
  const XmlDocPtr domain_doc = ParseXml(*domain_svg);
  ASSERT_NE(domain_doc, nullptr);
  const Frame frame = ReadFrame(domain_doc.get(), *whole.area);
  std::size_t checked = 0;
  for (const ArrowPx& a : ReadArrows(domain_doc.get())) {
    const Vec2 d = a.tip - a.tail;
    if (d.norm() < 8.0) continue;  // 0.1 px rounding turns short arrows by up to a degree
    const Vec2 mid = 0.5 * (a.tail + a.tip);
    const Vec2 w = field.Velocity(frame.ToPlanar(mid.x(), mid.y()), 0.0, plan.depart_time);
    EXPECT_NEAR(std::remainder(std::atan2(-d.y(), d.x()) - std::atan2(w.y(), w.x()),
                               2.0 * std::numbers::pi),
                0.0, 1.5 * std::numbers::pi / 180.0);
    ++checked;
  }
  EXPECT_GT(checked, 50U);
}

}  // namespace
}  // namespace zermelo::core
