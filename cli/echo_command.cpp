// `swarm echo TOPIC` (like `ros2 topic echo`) and `swarm topics`.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>

#include "dds/swima_dds.h"
#include "mission_commands.h"

namespace swima::cli {
namespace {

using nlohmann::json;

json ToJson(const dds::AgentTelemetry& t) {
  return {{"agent_id", t.agent_id},
          {"seq", t.seq},
          {"time_s", t.time_s},
          {"psi_hat_rad", t.psi_hat_rad},
          {"psi_dot_hat_rad_s", t.psi_dot_hat_rad_s},
          {"psi_d_rad", t.psi_d_rad},
          {"u1", t.u1},
          {"u2", t.u2},
          {"battery_v", t.battery_v},
          {"soc", t.soc},
          {"firmware_state", t.firmware_state},
          {"brownouts", t.brownouts},
          {"commands_rejected", t.commands_rejected}};
}
json ToJson(const dds::TrackerPose& p) {
  return {{"agent_id", p.agent_id}, {"seq", p.seq}, {"stamp_s", p.stamp_s},
          {"x_m", p.x_m},           {"y_m", p.y_m}, {"psi_rad", p.psi_rad}};
}
json ToJson(const dds::HeadingCommand& c) {
  return {{"agent_id", c.agent_id},
          {"seq", c.seq},
          {"heading_rad", c.heading_rad},
          {"enable", c.enable}};
}
json ToJson(const dds::PollutionSample& s) {
  return {{"agent_id", s.agent_id}, {"seq", s.seq}, {"time_s", s.time_s}, {"reading", s.reading}};
}
json ToJson(const dds::Clock& c) {
  return {{"step", c.step}, {"time_s", c.time_s}, {"paused", c.paused}};
}
json ToJson(const dds::StepAck& a) {
  return {{"participant_id", a.participant_id}, {"step", a.step}};
}
json ToJson(const dds::MissionStatus& s) {
  return {{"time_s", s.time_s},
          {"phase", s.phase ? s.phase : ""},
          {"coverage_fraction", s.coverage_fraction},
          {"map_nrmse", s.map_nrmse},
          {"agents_alive", s.agents_alive},
          {"agents_total", s.agents_total},
          {"done", s.done},
          {"end_reason", s.end_reason ? s.end_reason : ""}};
}
json ToJson(const dds::Frame& f) {
  return {{"seq", f.seq},
          {"time_s", f.time_s},
          {"width", f.width},
          {"height", f.height},
          {"encoding", f.encoding ? f.encoding : ""},
          {"bytes", f.data._length}};
}
json ToJson(const dds::SimControl& c) {
  return {{"seq", c.seq},
          {"command", c.command ? c.command : ""},
          {"agent_id", c.agent_id},
          {"value", c.value}};
}

template <typename T>
uint32_t AgentOf(const T& s) {
  if constexpr (requires { s.agent_id; }) return s.agent_id;
  return 0;
}

template <typename T>
int Echo(uint32_t domain, long count, std::optional<uint32_t> agent, double timeout_s) {
  dds::Participant p(domain, "swarm-echo");
  dds::Reader<T> reader(p);
  long printed = 0;
  const auto start = std::chrono::steady_clock::now();
  while (count <= 0 || printed < count) {
    if (timeout_s > 0 &&
        std::chrono::steady_clock::now() - start > std::chrono::duration<double>(timeout_s))
      return printed > 0 ? 0 : 1;
    reader.WaitForData(std::chrono::milliseconds(100));
    for (const auto& s : reader.Take()) {
      if (!s.valid()) continue;
      if constexpr (requires { s.data().agent_id; })
        if (agent && AgentOf(s.data()) != *agent) continue;
      std::cout << ToJson(s.data()).dump() << '\n';
      if (count > 0 && ++printed >= count) break;
    }
    std::cout.flush();
  }
  return 0;
}

// No topic has a key (as ROS 2's): a per-agent topic's history holds every agent's samples.
struct TopicRow {
  const char* name;
  const char* type;
  const char* qos;
  const char* rate;
};
const TopicRow kTopics[] = {
    {"rt/swarm/agent_telemetry", "swarm_msgs::msg::dds_::AgentTelemetry_",
     "reliable, keep-last 2/agent, volatile", "10 Hz per agent"},
    {"rt/swarm/tracker_pose", "swarm_msgs::msg::dds_::TrackerPose_",
     "reliable, keep-last 2/agent, volatile", "10 Hz per agent"},
    {"rt/swarm/heading_command", "swarm_msgs::msg::dds_::HeadingCommand_",
     "reliable, keep-last 2/agent, volatile", "10 Hz per agent"},
    {"rt/swarm/pollution_sample", "swarm_msgs::msg::dds_::PollutionSample_",
     "reliable, keep-all, transient-local", "sensor rate per agent"},
    {"rt/swarm/mission_status", "swarm_msgs::msg::dds_::MissionStatus_",
     "reliable, keep-last 1, transient-local", "1 Hz"},
    {"rt/swarm/frame", "swarm_msgs::msg::dds_::Frame_", "reliable, keep-last 1, volatile",
     "frame rate"},
    {"rt/swarm/clock", "swarm_msgs::msg::dds_::Clock_", "reliable, keep-last 8, volatile", "10 Hz"},
    {"rt/swarm/step_ack", "swarm_msgs::msg::dds_::StepAck_", "reliable, keep-last 8, volatile",
     "10 Hz (lockstep)"},
    {"rt/swarm/sim_control", "swarm_msgs::msg::dds_::SimControl_",
     "reliable, keep-last 32, volatile", "on demand"},
};

int Topics(uint32_t domain, double settle_s) {
  std::printf("%-28s %-42s %-40s %s\n", "topic", "type", "qos", "rate");
  for (const auto& t : kTopics)
    std::printf("%-28s %-42s %-40s %s\n", t.name, t.type, t.qos, t.rate);
  dds::Participant p(domain, "swarm-topics");
  const auto snap = dds::Discover(p, std::chrono::milliseconds(static_cast<long>(settle_s * 1000)));
  std::map<std::string, int> names;
  for (const auto& d : snap.participants)
    ++names[d.name.empty() ? "(unnamed)"
                           : d.name.substr(0, d.name.find_last_not_of("0123456789") + 1)];
  std::printf("\nparticipants discovered on domain %u: %zu\n", domain, snap.participants.size());
  for (const auto& [n, c] : names) std::printf("  %-30s x %d\n", n.c_str(), c);
  std::printf("\ntopics in use:\n");
  for (const auto& t : dds::SummarizeTopics(snap))
    std::printf("  %-28s writers %u readers %u\n", t.topic_name.c_str(), t.writers, t.readers);
  return 0;
}

}  // namespace

void AddEchoCommands(CLI::App& app) {
  struct EchoArgs {
    std::string topic;
    long count = 0;
    std::optional<uint32_t> agent;
    uint32_t domain = 0;
    double timeout_s = 0;
  };
  auto a = std::make_shared<EchoArgs>();
  auto* echo = app.add_subcommand("echo", "Print a topic's samples as JSON lines");
  echo->add_option("topic", a->topic,
                   "Topic: agent_telemetry, tracker_pose, heading_command, "
                   "pollution_sample, mission_status, frame, clock, step_ack, "
                   "sim_control (with or without rt/swarm/)")
      ->required();
  echo->add_option("--count", a->count, "Stop after N samples");
  echo->add_option("--agent", a->agent, "Only this agent id");
  echo->add_option("--domain", a->domain, "DDS domain id")->check(CLI::Range(0, 232));
  echo->add_option("--timeout", a->timeout_s, "Give up after S seconds (exit 1 if nothing came)");
  echo->callback([a]() {
    dds::UseProjectConfigUnlessSet();
    std::string t = a->topic;
    if (t.rfind("rt/swarm/", 0) == 0) t = t.substr(9);
    if (t.rfind("/swarm/", 0) == 0) t = t.substr(7);
    int rc = 0;
    if (t == "agent_telemetry")
      rc = Echo<dds::AgentTelemetry>(a->domain, a->count, a->agent, a->timeout_s);
    else if (t == "tracker_pose")
      rc = Echo<dds::TrackerPose>(a->domain, a->count, a->agent, a->timeout_s);
    else if (t == "heading_command")
      rc = Echo<dds::HeadingCommand>(a->domain, a->count, a->agent, a->timeout_s);
    else if (t == "pollution_sample")
      rc = Echo<dds::PollutionSample>(a->domain, a->count, a->agent, a->timeout_s);
    else if (t == "mission_status")
      rc = Echo<dds::MissionStatus>(a->domain, a->count, a->agent, a->timeout_s);
    else if (t == "frame")
      rc = Echo<dds::Frame>(a->domain, a->count, a->agent, a->timeout_s);
    else if (t == "clock")
      rc = Echo<dds::Clock>(a->domain, a->count, a->agent, a->timeout_s);
    else if (t == "step_ack")
      rc = Echo<dds::StepAck>(a->domain, a->count, a->agent, a->timeout_s);
    else if (t == "sim_control")
      rc = Echo<dds::SimControl>(a->domain, a->count, a->agent, a->timeout_s);
    else
      throw std::invalid_argument("unknown topic '" + a->topic + "' (see 'swarm topics')");
    if (rc != 0) throw CLI::RuntimeError(rc);
  });

  auto domain = std::make_shared<uint32_t>(0);
  auto settle = std::make_shared<double>(2.0);
  auto* topics = app.add_subcommand("topics",
                                    "List the topics (type, QoS, rate) and the "
                                    "participants discovered");
  topics->add_option("--domain", *domain, "DDS domain id")->check(CLI::Range(0, 232));
  topics->add_option("--wait", *settle, "Seconds of discovery before listing")
      ->check(CLI::Range(0.0, 600.0));
  topics->callback([domain, settle]() {
    dds::UseProjectConfigUnlessSet();
    Topics(*domain, *settle);
  });
}

}  // namespace swima::cli
