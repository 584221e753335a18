// telemetry_publisher: stands in for the simulation in the interop test. One process, N
// participants (one per agent, as the simulation has them), each with its own
// Writer<AgentTelemetry>, publishing at a fixed rate until --duration passes or SIGTERM.
//
//   telemetry_publisher --agents N [--rate-hz R] [--duration S] [--domain D]
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "dds/participant.h"
#include "dds/project_config.h"
#include "dds/writer.h"

namespace {

volatile std::sig_atomic_t g_stop = 0;  // set by SIGTERM/SIGINT only

void OnSignal(int) {
  g_stop = 1;
}

struct Args {
  uint32_t agents = 50;
  double rate_hz = 10.0;
  double duration_s = 10.0;
  uint32_t domain = 0;
};

Args Parse(int argc, char** argv) {
  Args args;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i];
    const char* value = argv[i + 1];
    if (key == "--agents") {
      args.agents = static_cast<uint32_t>(std::strtoul(value, nullptr, 10));
    } else if (key == "--rate-hz") {
      args.rate_hz = std::strtod(value, nullptr);
    } else if (key == "--duration") {
      args.duration_s = std::strtod(value, nullptr);
    } else if (key == "--domain") {
      args.domain = static_cast<uint32_t>(std::strtoul(value, nullptr, 10));
    } else {
      throw std::invalid_argument("telemetry_publisher: unknown option " + key);
    }
  }
  if (args.rate_hz <= 0.0)
    throw std::invalid_argument("telemetry_publisher: --rate-hz must be > 0");
  return args;
}

struct Agent {
  swima::dds::Participant participant;
  swima::dds::Writer<swima::dds::AgentTelemetry> writer;
  explicit Agent(uint32_t domain, uint32_t id)
      : participant(domain, "agent-" + std::to_string(id)), writer(participant) {}
};

}  // namespace

int main(int argc, char** argv) {
  using namespace std::chrono;
  try {
    const Args args = Parse(argc, argv);
    std::signal(SIGTERM, OnSignal);
    std::signal(SIGINT, OnSignal);
    swima::dds::UseProjectConfigUnlessSet();

    const auto start = steady_clock::now();
    std::vector<std::unique_ptr<Agent>> agents;
    agents.reserve(args.agents);
    for (uint32_t id = 0; id < args.agents; ++id) {
      agents.push_back(std::make_unique<Agent>(args.domain, id));
    }
    std::printf("{\"publisher\":\"swima_dds\",\"agents\":%u,\"created_s\":%.3f}\n", args.agents,
                duration<double>(steady_clock::now() - start).count());
    std::fflush(stdout);

    const auto period = duration_cast<steady_clock::duration>(duration<double>(1.0 / args.rate_hz));
    const auto end =
        start + duration_cast<steady_clock::duration>(duration<double>(args.duration_s));
    auto next = steady_clock::now();
    uint32_t seq = 0;
    uint64_t writes = 0;
    while (g_stop == 0 && steady_clock::now() < end) {
      const double t = duration<double>(steady_clock::now() - start).count();
      for (uint32_t id = 0; id < args.agents; ++id) {
        swima::dds::AgentTelemetry sample{};
        sample.agent_id = id;
        sample.seq = seq;
        sample.time_s = t;
        sample.psi_hat_rad = std::fmod(0.1 * t + id, 6.283185307179586);
        // Fields the subscribers check (see kCheck* in c_subscriber.c): a decoding that gets
        // an offset or a type wrong shows up as a decode error, not as a silent success.
        sample.u1 = 0.5;
        sample.u2 = -0.25;
        sample.battery_v = 3.7;
        sample.soc = 1.0;
        sample.firmware_state = static_cast<uint8_t>(id % 5);
        sample.brownouts = id;
        sample.commands_rejected = 2 * id + 1;
        agents[id]->writer.Write(sample);
        ++writes;
      }
      ++seq;
      next += period;
      std::this_thread::sleep_until(next);
    }
    std::printf("{\"publisher\":\"swima_dds\",\"writes\":%llu,\"ran_s\":%.3f}\n",
                static_cast<unsigned long long>(writes),
                duration<double>(steady_clock::now() - start).count());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
}
