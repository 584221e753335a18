// The agents section: count, placement rule, battery, firmware overrides.
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "mission/detail/parse_sections.h"
#include "mission/load_mission.h"
#include "mission/placement.h"

namespace swima::mission::detail {

using namespace std::string_literals;
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

// keys each rule reads (besides rule, heading_deg, clearance_m, min_spacing_m).
bool KeyBelongsToRule(std::string_view key, PlacementRule rule) {
  if (key == "area" || key == "spacing_m") return rule == PlacementRule::kGrid;
  if (key == "from" || key == "to") return rule == PlacementRule::kLine;
  if (key == "poses") return rule == PlacementRule::kExplicit;
  return true;
}

std::string_view RuleOfKey(std::string_view key) {
  if (key == "area" || key == "spacing_m") return "grid";
  if (key == "from" || key == "to") return "line";
  return "explicit";
}

std::vector<StartPose> ParsePoses(const Field& field, const PondConfig& pond,
                                  const Placement& placement) {
  const std::vector<Field> items = field.Items(kMaxAgents);
  if (items.empty()) field.Fail("the explicit placement needs at least one pose");
  std::vector<StartPose> poses;
  std::vector<geom::Vec2> positions;
  poses.reserve(items.size());
  for (const Field& item : items) {
    const YAML::Node& n = item.node();
    if (!n.IsSequence() || (n.size() != 2 && n.size() != 3)) {
      item.Fail("expected a pose [x, y] or [x, y, heading_deg], got "s + item.Describe());
    }
    const std::vector<Field> values = item.Items(3);
    StartPose pose;
    pose.position_m = {values[0].NumberIn(-kMaxCoordinateM, kMaxCoordinateM),
                       values[1].NumberIn(-kMaxCoordinateM, kMaxCoordinateM)};
    pose.heading_rad =
        values.size() == 3 ? values[2].NumberIn(-360.0, 360.0) * kDegToRad : placement.heading_rad;
    if (const auto why = WhyPositionBlocked(pond, pose.position_m, placement.clearance_m)) {
      item.Fail("pose "s + FormatPoint(pose.position_m) + " is " + *why);
    }
    poses.push_back(pose);
    positions.push_back(pose.position_m);
  }
  if (const auto pair = FindTooClosePair(positions, placement.min_spacing_m)) {
    const auto [i, j] = *pair;
    items[j].Fail("poses "s + std::to_string(i) + " and " + std::to_string(j) + " are " +
                  FormatNumber(geom::Distance(positions[i], positions[j])) +
                  " m apart (min_spacing_m " + FormatNumber(placement.min_spacing_m) + ")");
  }
  return poses;
}

Placement ParsePlacement(const Field& field, const PondConfig& pond) {
  Placement p;
  p.mark = field.mark();
  const MapFields m = field.Map({"rule", "area", "spacing_m", "from", "to", "poses", "heading_deg",
                                 "clearance_m", "min_spacing_m"});
  const std::string rule = m.Require("rule").Choice({"grid", "line", "explicit"});
  p.rule = rule == "grid"   ? PlacementRule::kGrid
           : rule == "line" ? PlacementRule::kLine
                            : PlacementRule::kExplicit;
  for (const char* key : {"area", "spacing_m", "from", "to", "poses"}) {
    if (const auto f = m.Get(key); f && !KeyBelongsToRule(key, p.rule)) {
      f->Fail("'"s + std::string(key) + "' is used only by rule " + std::string(RuleOfKey(key)) +
              ", not " + rule);
    }
  }
  if (auto f = m.Get("heading_deg")) p.heading_rad = f->NumberIn(-360.0, 360.0) * kDegToRad;
  if (auto f = m.Get("clearance_m")) p.clearance_m = f->NonNegative(100.0);
  if (auto f = m.Get("min_spacing_m")) p.min_spacing_m = f->Positive(100.0);

  switch (p.rule) {
    case PlacementRule::kGrid:
      if (auto f = m.Get("area")) {
        geom::Polygon area = ParseShape(*f);
        if (!geom::PolygonWithin(area, pond.boundary)) {
          f->Fail("the placement area is not inside the pond boundary");
        }
        p.area = std::move(area);
      }
      if (auto f = m.Get("spacing_m")) {
        p.spacing_m = f->Positive(1000.0);
        if (*p.spacing_m < p.min_spacing_m) {
          f->Fail("must be at least min_spacing_m ("s + FormatNumber(p.min_spacing_m) +
                  " m), got " + FormatNumber(*p.spacing_m));
        }
      }
      break;
    case PlacementRule::kLine: {
      p.line_from_m = m.Require("from").Point();
      const Field to = m.Require("to");
      p.line_to_m = to.Point();
      if (p.line_from_m == p.line_to_m) to.Fail("the line's ends must differ");
      break;
    }
    case PlacementRule::kExplicit:
      p.poses = ParsePoses(m.Require("poses"), pond, p);
      break;
  }
  return p;
}

FirmwareOverrides ParseFirmware(const Field& field) {
  FirmwareOverrides fw;
  const MapFields m = field.Map({"c_e", "u_max", "c_p", "c_i", "c_1", "c_2", "t_s", "f_a_hz",
                                 "failsafe_hold_s", "failsafe_stop_s"});
  if (auto f = m.Get("c_e")) fw.c_e = f->NumberIn(0.0, 1.0);
  if (auto f = m.Get("u_max")) fw.u_max = f->Positive(1.0);
  if (auto f = m.Get("c_p")) fw.c_p = f->NonNegative(1e6);
  if (auto f = m.Get("c_i")) fw.c_i = f->NonNegative(1e6);
  if (auto f = m.Get("c_1")) fw.c_1 = f->Positive(1e3);
  if (auto f = m.Get("c_2")) fw.c_2 = f->Positive(1e3);
  if (auto f = m.Get("t_s")) fw.t_s_s = f->Positive(1.0);
  if (auto f = m.Get("f_a_hz")) fw.f_a_hz = f->Positive(1000.0);
  if (auto f = m.Get("failsafe_hold_s")) fw.failsafe_hold_s = f->NonNegative(3600.0);
  if (auto f = m.Get("failsafe_stop_s")) fw.failsafe_stop_s = f->NonNegative(3600.0);
  return fw;
}

}  // namespace

AgentsConfig ParseAgents(const Field& field, const PondConfig& pond) {
  AgentsConfig agents;
  const MapFields m =
      field.Map({"count", "placement", "battery_capacity_mah", "firmware", "ideal_regulator"});
  agents.placement = ParsePlacement(m.Require("placement"), pond);

  const auto count = m.Get("count");
  if (count) {
    agents.count =
        static_cast<std::size_t>(count->Integer(1, static_cast<std::int64_t>(kMaxAgents)));
  } else if (agents.placement.rule == PlacementRule::kExplicit) {
    agents.count = agents.placement.poses.size();
  } else {
    m.Require("count");  // throws: generated placements need a count
  }
  if (auto f = m.Get("battery_capacity_mah")) agents.battery_capacity_mah = f->Positive(1e4);
  if (auto f = m.Get("firmware")) agents.firmware = ParseFirmware(*f);
  if (auto f = m.Get("ideal_regulator")) agents.ideal_regulator = f->Bool();

  // the file's own count must fit its rule.
  try {
    (void)ExpandPlacement(pond, agents.placement, agents.count);
  } catch (const std::invalid_argument& e) {
    const Field blame = count ? *count : *m.Get("placement");
    blame.FailAt(field.path() + ".count", e.what());
  }
  return agents;
}

}  // namespace swima::mission::detail
