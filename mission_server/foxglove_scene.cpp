#include "foxglove_scene.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "util/base64.h"

namespace swima::server {
namespace {

using nlohmann::json;

// Swima is 40 mm long (Trygstad et al.): the arrow spans the body, head at the front
constexpr double kShaftLengthM = 0.028;
constexpr double kHeadLengthM = 0.012;
constexpr double kBodyWidthM = 0.016;
constexpr double kLineThicknessM = 0.01;

json Time(uint64_t t_ns) {
  return {{"sec", t_ns / 1'000'000'000u}, {"nsec", t_ns % 1'000'000'000u}};
}
json Vec(double x, double y, double z = 0) {
  return {{"x", x}, {"y", y}, {"z", z}};
}
json Color(double r, double g, double b, double a = 1) {
  return {{"r", r}, {"g", g}, {"b", b}, {"a", a}};
}
// a pose in the pond's plane: yaw `psi_rad` about +z
json Pose(double x, double y, double z, double psi_rad) {
  return {{"position", Vec(x, y, z)},
          {"orientation",
           {{"x", 0.0}, {"y", 0.0}, {"z", std::sin(psi_rad / 2)}, {"w", std::cos(psi_rad / 2)}}}};
}

json Entity(const std::string& id, uint64_t t_ns) {
  return {{"timestamp", Time(t_ns)},    {"frame_id", "pond"},     {"id", id},
          {"lifetime", Time(0)},        {"frame_locked", false},  {"metadata", json::array()},
          {"arrows", json::array()},    {"cubes", json::array()}, {"spheres", json::array()},
          {"cylinders", json::array()}, {"lines", json::array()}, {"triangles", json::array()},
          {"texts", json::array()},     {"models", json::array()}};
}

json ClosedLine(const geom::Polygon& polygon, const json& color) {
  json points = json::array();
  for (const geom::Vec2& p : polygon) points.push_back(Vec(p.x, p.y));
  if (!polygon.empty()) points.push_back(Vec(polygon.front().x, polygon.front().y));
  return {{"type", 0},  // LINE_STRIP
          {"pose", Pose(0, 0, 0, 0)},
          {"thickness", kLineThicknessM},
          {"scale_invariant", false},
          {"points", points},
          {"color", color},
          {"colors", json::array()},
          {"indices", json::array()}};
}

json HealthColor(AgentHealth h) {
  switch (h) {
    case AgentHealth::kRunning:
      return Color(0.1, 0.75, 0.3);
    case AgentHealth::kBrownedOut:
      return Color(1.0, 0.6, 0.0);
    case AgentHealth::kFailsafe:
      return Color(0.9, 0.1, 0.1);
    case AgentHealth::kOff:
      return Color(0.2, 0.2, 0.2);
    default:
      return Color(0.6, 0.6, 0.6);  // booting
  }
}

json AgentEntity(uint32_t id, const AgentDisplay& a, uint64_t t_ns) {
  json e = Entity("agent_" + std::to_string(id), t_ns);
  // the arrow starts at the tail: the body's centre is the tracked position
  const double back_m = (kShaftLengthM + kHeadLengthM) / 2;
  e["arrows"].push_back({{"pose", Pose(a.x_m - back_m * std::cos(a.psi_rad),
                                       a.y_m - back_m * std::sin(a.psi_rad), 0, a.psi_rad)},
                         {"shaft_length", kShaftLengthM},
                         {"shaft_diameter", kBodyWidthM / 2},
                         {"head_length", kHeadLengthM},
                         {"head_diameter", kBodyWidthM},
                         {"color", HealthColor(a.firmware_state)}});
  e["texts"].push_back({{"pose", Pose(a.x_m, a.y_m, 0.03, 0)},
                        {"billboard", true},
                        {"font_size", 14},
                        {"scale_invariant", true},
                        {"color", Color(1, 1, 1)},
                        {"text", std::to_string(id)}});
  e["metadata"] =
      json::array({{{"key", "firmware_state"}, {"value", AgentHealthName(a.firmware_state)}},
                   {{"key", "soc"}, {"value", std::to_string(a.soc)}}});
  return e;
}

// JSON Schemas of the fields sent (Foxglove matches the panels by the schema name)
std::string TimeSchema() {
  return R"({"type":"object","properties":{"sec":{"type":"integer"},"nsec":{"type":"integer"}}})";
}
std::string SceneUpdateSchema() {
  return R"({"title":"foxglove.SceneUpdate","type":"object","properties":{)"
         R"("deletions":{"type":"array"},"entities":{"type":"array","items":{"type":"object",)"
         R"("properties":{"timestamp":)" +
         TimeSchema() + R"(,"frame_id":{"type":"string"},"id":{"type":"string"},"lifetime":)" +
         TimeSchema() +
         R"(,"frame_locked":{"type":"boolean"},"metadata":{"type":"array"},)"
         R"("arrows":{"type":"array"},"cubes":{"type":"array"},"spheres":{"type":"array"},)"
         R"("cylinders":{"type":"array"},"lines":{"type":"array"},"triangles":{"type":"array"},)"
         R"("texts":{"type":"array"},"models":{"type":"array"}}}}}})";
}
std::string CompressedImageSchema() {
  return R"({"title":"foxglove.CompressedImage","type":"object","properties":{"timestamp":)" +
         TimeSchema() +
         R"(,"frame_id":{"type":"string"},)"
         R"("data":{"type":"string","contentEncoding":"base64"},"format":{"type":"string"}}})";
}

}  // namespace

std::vector<foxglove::WsChannel> SceneChannels() {
  return {
      {kSceneTopic, "json", "foxglove.SceneUpdate", "jsonschema", SceneUpdateSchema()},
      {kCameraTopic, "json", "foxglove.CompressedImage", "jsonschema", CompressedImageSchema()}};
}

std::string SceneUpdateJson(const mission::Mission& m, const std::vector<AgentDisplay>& agents,
                            uint64_t sim_time_ns) {
  json pond = Entity("pond", sim_time_ns);
  pond["lines"].push_back(ClosedLine(m.pond.boundary, Color(0.3, 0.6, 1.0)));
  for (const mission::Obstacle& o : m.pond.obstacles)
    pond["lines"].push_back(ClosedLine(o.polygon, Color(0.55, 0.45, 0.35)));
  json entities = json::array({pond});
  for (size_t i = 0; i < agents.size(); ++i)
    if (agents[i].seen)
      entities.push_back(AgentEntity(static_cast<uint32_t>(i), agents[i], sim_time_ns));
  return json{{"deletions", json::array()}, {"entities", entities}}.dump();
}

std::string CompressedImageJson(const std::vector<uint8_t>& image, const std::string& format,
                                uint64_t sim_time_ns) {
  const std::string_view bytes(reinterpret_cast<const char*>(image.data()), image.size());
  return json{{"timestamp", Time(sim_time_ns)},
              {"frame_id", "camera"},
              {"data", util::Base64(bytes)},
              {"format", format}}
      .dump();
}

}  // namespace swima::server
