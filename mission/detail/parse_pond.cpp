// Shapes, the pond and the survey region.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include "mission/detail/parse_sections.h"
#include "mission/placement.h"

namespace swima::mission::detail {

using namespace std::string_literals;
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr std::string_view kShapeHelp =
    "a list of [x, y] points, or a mapping with one of: points, rectangle, rounded_rectangle, "
    "ellipse, circle";

// [a, b] with both > 0 (sizes, radii).
geom::Vec2 PositivePair(const Field& field) {
  const geom::Vec2 v = field.Point();
  if (!(v.x > 0.0) || !(v.y > 0.0)) {
    field.Fail("both values must be greater than 0, got ["s + FormatNumber(v.x) + ", " +
               FormatNumber(v.y) + "]");
  }
  return v;
}

double RotationRad(const MapFields& m) {
  const auto f = m.Get("rotation_deg");
  return f ? f->NumberIn(-360.0, 360.0) * kDegToRad : 0.0;
}

// checks a polygon and returns it counter-clockwise. `vertex_fields` (one per vertex, may be
// empty for generated shapes) locate the offending vertex.
geom::Polygon CheckPolygon(const Field& field, geom::Polygon polygon,
                           std::vector<Field> vertex_fields) {
  // a closing vertex equal to the first is a common habit: drop it.
  if (polygon.size() > 3 && polygon.front() == polygon.back()) {
    polygon.pop_back();
    if (!vertex_fields.empty()) vertex_fields.pop_back();
  }
  const auto at = [&](std::size_t i) -> const Field& {
    return vertex_fields.empty() ? field : vertex_fields[i];
  };
  if (polygon.size() < 3) {
    field.Fail("a polygon needs at least 3 vertices, got "s + std::to_string(polygon.size()));
  }
  for (std::size_t i = 0; i + 1 < polygon.size(); ++i) {
    if (polygon[i] == polygon[i + 1]) {
      at(i + 1).Fail("repeated vertex "s + FormatPoint(polygon[i]) +
                     ": consecutive vertices must differ");
    }
  }
  // all vertices on one line (a bow tie has zero area too, but it crosses itself).
  bool collinear = true;
  for (std::size_t i = 2; i < polygon.size() && collinear; ++i) {
    collinear = geom::Cross(polygon[1] - polygon[0], polygon[i] - polygon[0]) == 0.0;
  }
  if (collinear) field.Fail("the polygon encloses no area (its vertices lie on one line)");
  if (const auto cross = geom::FindSelfIntersection(polygon)) {
    const std::size_t n = polygon.size();
    const auto [i, j] = *cross;
    at(i).Fail("the polygon crosses itself: edge "s + std::to_string(i) + " " +
               FormatPoint(polygon[i]) + "-" + FormatPoint(polygon[(i + 1) % n]) + " meets edge " +
               std::to_string(j) + " " + FormatPoint(polygon[j]) + "-" +
               FormatPoint(polygon[(j + 1) % n]));
  }
  if (!(geom::Area(polygon) > 0.0)) field.Fail("the polygon encloses no area");
  return geom::MakeCounterClockwise(std::move(polygon));
}

geom::Polygon ParsePoints(const Field& field) {
  std::vector<Field> items = field.Items(kMaxPolygonVertices);
  geom::Polygon polygon;
  polygon.reserve(items.size());
  for (const Field& item : items) polygon.push_back(item.Point());
  return CheckPolygon(field, std::move(polygon), std::move(items));
}

geom::Polygon ParseRectangle(const Field& field) {
  const MapFields m = field.Map({"center", "size", "min", "max", "rotation_deg"});
  const bool by_center = m.Has("center") || m.Has("size");
  const bool by_corners = m.Has("min") || m.Has("max");
  if (by_center == by_corners) {
    field.Fail("give either center and size, or min and max");
  }
  if (by_center) {
    const geom::Vec2 center = m.Require("center").Point();
    const geom::Vec2 size = PositivePair(m.Require("size"));
    return CheckPolygon(field, geom::MakeRectangle(center, size.x, size.y, RotationRad(m)), {});
  }
  const Field max_field = m.Require("max");
  const geom::Vec2 lo = m.Require("min").Point();
  const geom::Vec2 hi = max_field.Point();
  if (!(hi.x > lo.x) || !(hi.y > lo.y)) {
    max_field.Fail("max "s + FormatPoint(hi) + " must be above and right of min " +
                   FormatPoint(lo));
  }
  return CheckPolygon(
      field, geom::MakeRectangle((lo + hi) * 0.5, hi.x - lo.x, hi.y - lo.y, RotationRad(m)), {});
}

geom::Polygon ParseRoundedRectangle(const Field& field) {
  const MapFields m =
      field.Map({"center", "size", "corner_radius_m", "corner_segments", "rotation_deg"});
  const geom::Vec2 center = m.Require("center").Point();
  const geom::Vec2 size = PositivePair(m.Require("size"));
  const Field radius_field = m.Require("corner_radius_m");
  const double radius = radius_field.NonNegative();
  if (radius > 0.5 * std::min(size.x, size.y)) {
    radius_field.Fail("must be at most half the shorter side ("s +
                      FormatNumber(0.5 * std::min(size.x, size.y)) + " m), got " +
                      FormatNumber(radius));
  }
  const auto seg = m.Get("corner_segments");
  const int segments = seg ? static_cast<int>(seg->Integer(1, 256)) : 8;
  return CheckPolygon(
      field, geom::MakeRoundedRectangle(center, size.x, size.y, radius, segments, RotationRad(m)),
      {});
}

geom::Polygon ParseEllipse(const Field& field) {
  const MapFields m = field.Map({"center", "radii", "segments", "rotation_deg"});
  const geom::Vec2 center = m.Require("center").Point();
  const geom::Vec2 radii = PositivePair(m.Require("radii"));
  const auto seg = m.Get("segments");
  const int segments = seg ? static_cast<int>(seg->Integer(3, 4096)) : 32;
  return CheckPolygon(field, geom::MakeEllipse(center, radii.x, radii.y, segments, RotationRad(m)),
                      {});
}

geom::Polygon ParseCircle(const Field& field) {
  const MapFields m = field.Map({"center", "radius_m", "segments"});
  const geom::Vec2 center = m.Require("center").Point();
  const double radius = m.Require("radius_m").Positive();
  const auto seg = m.Get("segments");
  const int segments = seg ? static_cast<int>(seg->Integer(3, 4096)) : 32;
  return CheckPolygon(field, geom::MakeEllipse(center, radius, radius, segments), {});
}

TrackerConfig ParseTracker(const Field& field) {
  TrackerConfig t;
  const MapFields m = field.Map({"rate_hz", "position_noise_m", "heading_noise_deg", "latency_s"});
  if (auto f = m.Get("rate_hz")) t.rate_hz = f->AtLeast(kMinTrackerRateHz, 1000.0, kRateReason);
  if (auto f = m.Get("position_noise_m")) t.position_noise_m = f->NonNegative(10.0);
  if (auto f = m.Get("heading_noise_deg")) t.heading_noise_rad = f->NonNegative(180.0) * kDegToRad;
  if (auto f = m.Get("latency_s")) t.latency_s = f->NonNegative(60.0);
  return t;
}

// The lanes a swath implies over the region (kMaxSurveyLanes); `blame` is swath_m, or the
// survey section when the default swath meets a huge region.
void CheckLaneCount(const Field& blame, const std::string& path, const SurveyConfig& survey) {
  const geom::Box box = geom::BoundingBox(survey.region);
  const double width_m = box.max.x - box.min.x;
  const double height_m = box.max.y - box.min.y;
  const double lanes = std::ceil(std::max(width_m, height_m) / survey.swath_m);
  if (lanes > kMaxSurveyLanes) {
    blame.FailAt(path, "a "s + FormatNumber(survey.swath_m) + " m swath over the " +
                           FormatNumber(width_m) + " m x " + FormatNumber(height_m) +
                           " m survey region makes up to " + FormatNumber(lanes) +
                           " lanes (at most " + FormatNumber(kMaxSurveyLanes) +
                           "); use a swath_m of at least " +
                           FormatNumber(std::max(width_m, height_m) / kMaxSurveyLanes) + " m");
  }
}

}  // namespace

geom::Polygon ParseShape(const Field& field) {
  if (field.node().IsSequence()) return ParsePoints(field);
  if (!field.node().IsMap()) {
    field.Fail("expected a shape ("s + std::string(kShapeHelp) + "), got " + field.Describe());
  }
  const MapFields m = field.Map({"points", "rectangle", "rounded_rectangle", "ellipse", "circle"});
  std::vector<std::string> given;
  for (const char* k : {"points", "rectangle", "rounded_rectangle", "ellipse", "circle"}) {
    if (m.Has(k)) given.emplace_back(k);
  }
  if (given.size() != 1) {
    field.Fail(
        "expected exactly one of points, rectangle, rounded_rectangle, ellipse, circle; got "s +
        (given.empty() ? std::string("none") : given[0] + " and " + given[1]));
  }
  const Field shape = *m.Get(given[0]);
  if (given[0] == "points") return ParsePoints(shape);
  if (given[0] == "rectangle") return ParseRectangle(shape);
  if (given[0] == "rounded_rectangle") return ParseRoundedRectangle(shape);
  if (given[0] == "ellipse") return ParseEllipse(shape);
  return ParseCircle(shape);
}

PondConfig ParsePond(const Field& field) {
  PondConfig pond;
  const MapFields m = field.Map({"boundary", "obstacles", "start_area", "current_m_s", "tracker"});
  pond.boundary = geom::CcwPolygon(ParseShape(m.Require("boundary")));

  if (auto obstacles = m.Get("obstacles")) {
    std::set<std::string> names;
    std::size_t index = 0;
    for (const Field& item : obstacles->Items(kMaxObstacles)) {
      Obstacle obstacle;
      obstacle.name = "obstacle"s + std::to_string(index);
      if (item.node().IsSequence()) {
        obstacle.polygon = geom::CcwPolygon(ParseShape(item));
      } else if (item.node().IsMap()) {
        const MapFields om = item.Map({"name", "shape"});
        if (auto name = om.Get("name")) {
          obstacle.name = name->Text();
          if (obstacle.name.empty()) name->Fail("the name must not be empty");
        }
        obstacle.polygon = geom::CcwPolygon(ParseShape(om.Require("shape")));
      } else {
        item.Fail("expected an obstacle (a list of [x, y] points, or {name, shape}), got "s +
                  item.Describe());
      }
      if (!names.insert(obstacle.name).second) {
        item.Fail("another obstacle is already named '"s + obstacle.name + "'");
      }
      if (!geom::PolygonWithin(obstacle.polygon, pond.boundary)) {
        item.Fail("obstacle '"s + obstacle.name + "' is not inside the pond boundary");
      }
      pond.obstacles.push_back(std::move(obstacle));
      ++index;
    }
  }

  if (auto area = m.Get("start_area")) {
    geom::Polygon polygon = ParseShape(*area);
    if (!geom::PolygonWithin(polygon, pond.boundary)) {
      area->Fail("the start area is not inside the pond boundary");
    }
    pond.start_area = std::move(polygon);
  }

  if (auto current = m.Get("current_m_s")) {
    pond.current_m_s = current->Point();
    if (geom::Length(pond.current_m_s) > 10.0) {
      current->Fail("a current of "s + FormatNumber(geom::Length(pond.current_m_s)) +
                    " m/s is out of range (at most 10 m/s)");
    }
  }
  if (auto tracker = m.Get("tracker")) pond.tracker = ParseTracker(*tracker);
  return pond;
}

SurveyConfig ParseSurvey(const Field& field, const PondConfig& pond) {
  SurveyConfig survey;
  const MapFields m = field.Map({"region", "margin_m", "swath_m", "reserve_fraction",
                                 "retrieval_point", "adaptive", "plan_time_limit_s"});
  const auto margin = m.Get("margin_m");
  if (margin) survey.margin_m = margin->NonNegative();

  if (auto region = m.Get("region")) {
    if (margin) margin->Fail("margin_m applies only without a region: give one or the other");
    survey.region = geom::CcwPolygon(ParseShape(*region));
    if (!geom::PolygonWithin(survey.region, pond.boundary)) {
      region->Fail("the survey region is not inside the pond boundary");
    }
  } else if (survey.margin_m == 0.0) {
    survey.region = pond.boundary;
  } else {
    auto inset = geom::InsetPolygon(pond.boundary, survey.margin_m);
    if (!inset) {
      const Field& blame = margin ? *margin : field;
      blame.FailAt(field.path() + ".margin_m",
                   "cannot inset the pond boundary by "s + FormatNumber(survey.margin_m) +
                       " m (the pond is too narrow or too irregular); give survey.region");
    }
    survey.region = std::move(*inset);
  }

  const auto swath = m.Get("swath_m");
  if (swath) survey.swath_m = swath->Positive(1000.0);
  CheckLaneCount(swath ? *swath : field, field.path() + ".swath_m", survey);
  if (auto f = m.Get("plan_time_limit_s")) survey.plan_time_limit_s = f->Positive(86400.0);
  if (auto f = m.Get("reserve_fraction")) survey.reserve_fraction = f->NumberIn(0.0, 0.95);
  if (auto f = m.Get("retrieval_point")) {
    const geom::Vec2 p = f->Point();
    if (const auto why = WhyPositionBlocked(pond, p, 0.0)) {
      f->Fail("the retrieval point "s + FormatPoint(p) + " is " + *why);
    }
    survey.retrieval_point_m = p;
  }
  if (auto f = m.Get("adaptive")) survey.adaptive = f->Bool();
  return survey;
}

}  // namespace swima::mission::detail
