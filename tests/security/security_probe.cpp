// An outside participant for the DDS Security test (run_security_test.sh), one mode per run:
//
//   security_probe read    --domain D --seconds S [--secure DIR --tool NAME]
//       Reads agent telemetry for S seconds in every agent's partition (and, without
//       credentials, in the default partition too), and the ROS 2 nodes announced on
//       ros_discovery_info; prints {"telemetry_samples":n,...,"ros_nodes":"a b"}.
//   security_probe inject  --domain D --seconds S --agents N --heading H [--secure DIR --tool NAME]
//       Writes a heading command H (enable, a huge seq) for every agent at 20 Hz for S seconds.
//   security_probe foreign --secure DIR --agent A --other B [--domain D]
//       As agent A's identity, creates a telemetry writer in agent B's partition (must be refused)
//       and one in its own (must be allowed); prints both outcomes.
//
// Without --secure the participant has no credentials at all (what any outside tool is).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "dds/swima_dds.h"

using namespace swima::dds;
using SteadyClock = std::chrono::steady_clock;

namespace {

struct Args {
  std::string mode;
  uint32_t domain = 0;
  double seconds = 5;
  uint32_t agents = 4;
  double heading = 0;
  std::string secure;
  std::string tool = "viewer";
  uint32_t agent = 0, other = 1;
};

Args Parse(int argc, char** argv) {
  Args a;
  if (argc < 2) {
    std::fprintf(stderr, "usage: security_probe read|inject|foreign [options]\n");
    std::exit(2);
  }
  a.mode = argv[1];
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--domain")
      a.domain = static_cast<uint32_t>(std::stoul(v));
    else if (k == "--seconds")
      a.seconds = std::stod(v);
    else if (k == "--agents")
      a.agents = static_cast<uint32_t>(std::stoul(v));
    else if (k == "--heading")
      a.heading = std::stod(v);
    else if (k == "--secure")
      a.secure = v;
    else if (k == "--tool")
      a.tool = v;
    else if (k == "--agent")
      a.agent = static_cast<uint32_t>(std::stoul(v));
    else if (k == "--other")
      a.other = static_cast<uint32_t>(std::stoul(v));
    else {
      std::fprintf(stderr, "security_probe: unknown option %s\n", k.c_str());
      std::exit(2);
    }
  }
  return a;
}

std::optional<SecurityFiles> ToolFiles(const Args& a) {
  if (a.secure.empty()) return std::nullopt;
  return ToolSecurityFiles(a.secure, a.tool);
}

int Read(const Args& a) {
  Participant p(a.domain, "security-probe-reader", ToolFiles(a));
  // Secure runs publish telemetry in the agents' partitions, which a tool's grant names; open
  // runs in the default partition. Without credentials the probe tries both.
  std::vector<Reader<AgentTelemetry>> readers;
  readers.emplace_back(p, qos::Telemetry().Partition(kAllAgentsPartition));
  if (a.secure.empty()) {
    try {  // refused when CYCLONEDDS_URI gives this process a tool's credentials
      readers.emplace_back(p);
    } catch (const Error& e) {
      if (e.code() != DDS_RETCODE_NOT_ALLOWED_BY_SECURITY) throw;
    }
  }
  // each participant's announcement is one sample of the one (keyless) instance: with the
  // writers' keep-last 1, two announcements that arrive together (both matched at the end of
  // the same security handshake) would leave only the later; keep every one until taken
  Reader<ParticipantEntitiesInfo> graph(p, qos::RosDiscoveryInfo().KeepLast(64));
  std::set<std::string> nodes;
  long samples = 0;
  std::set<uint32_t> seen;
  double first_s = -1;
  const auto start = SteadyClock::now();
  while (SteadyClock::now() - start < std::chrono::duration<double>(a.seconds)) {
    for (auto& r : readers) {
      for (const auto& s : r.Take()) {
        if (!s.valid()) continue;
        ++samples;
        seen.insert(s.data().agent_id);
        if (first_s < 0)
          first_s = std::chrono::duration<double>(SteadyClock::now() - start).count();
      }
    }
    for (const auto& s : graph.Take()) {
      if (!s.valid()) continue;
      const auto& infos = s.data().node_entities_info_seq;
      for (uint32_t i = 0; i < infos._length; ++i) nodes.insert(infos._buffer[i].node_name);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::string node_list;
  for (const std::string& n : nodes) node_list += (node_list.empty() ? "" : " ") + n;
  std::printf(
      "{\"telemetry_samples\":%ld,\"agents_seen\":%zu,\"first_sample_after_s\":%.2f,"
      "\"ros_nodes\":\"%s\"}\n",
      samples, seen.size(), first_s, node_list.c_str());
  return 0;
}

int Inject(const Args& a) {
  Participant p(a.domain, "security-probe-injector", ToolFiles(a));
  Writer<HeadingCommand> w(p);
  long sent = 0;
  uint32_t max_matched = 0;
  uint32_t seq = 3000000000u;
  const auto start = SteadyClock::now();
  while (SteadyClock::now() - start < std::chrono::duration<double>(a.seconds)) {
    for (uint32_t id = 0; id < a.agents; ++id) {
      HeadingCommand c{};
      c.agent_id = id;
      c.seq = seq;
      c.heading_rad = a.heading;
      c.enable = true;
      w.Write(c);
      ++sent;
    }
    ++seq;
    max_matched = std::max(max_matched, w.MatchedSubscriptions());
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::printf("{\"commands_sent\":%ld,\"max_matched_readers\":%u}\n", sent, max_matched);
  return 0;
}

int Foreign(const Args& a) {
  if (a.secure.empty()) {
    std::fprintf(stderr, "security_probe foreign: needs --secure DIR\n");
    return 2;
  }
  Participant p(a.domain, "security-probe-agent-" + std::to_string(a.agent),
                SecurityFilesFor(a.secure, SecurityRole::kAgent, a.agent));
  auto attempt = [&](uint32_t partition_of) -> std::string {
    try {
      Writer<AgentTelemetry> w(p, qos::Telemetry().Partition(AgentPartition(partition_of)));
      return "allowed";
    } catch (const Error& e) {
      return e.code() == DDS_RETCODE_NOT_ALLOWED_BY_SECURITY ? "refused" : "error";
    }
  };
  const std::string other = attempt(a.other);
  const std::string own = attempt(a.agent);
  std::printf("{\"other_partition\":\"%s\",\"own_partition\":\"%s\"}\n", other.c_str(),
              own.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const Args a = Parse(argc, argv);
  UseProjectConfigUnlessSet();
  try {
    if (a.mode == "read") return Read(a);
    if (a.mode == "inject") return Inject(a);
    if (a.mode == "foreign") return Foreign(a);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "security_probe %s: %s\n", a.mode.c_str(), e.what());
    return 1;
  }
  std::fprintf(stderr, "security_probe: unknown mode %s\n", a.mode.c_str());
  return 2;
}
