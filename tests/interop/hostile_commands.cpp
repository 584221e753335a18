// A hostile outside participant on the heading-command topic: non-finite headings, an unknown
// agent id, stale sequence numbers, then a flood of NaN commands at --rate-hz for --seconds.
// Usage: hostile_commands --domain D --agents N [--rate-hz 10000] [--seconds 3]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <thread>

#include "dds/swima_dds.h"

using namespace swima::dds;

int main(int argc, char** argv) {
  uint32_t domain = 0, agents = 8;
  double rate_hz = 10000, seconds = 3;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    if (k == "--domain")
      domain = static_cast<uint32_t>(std::atoi(argv[i + 1]));
    else if (k == "--agents")
      agents = static_cast<uint32_t>(std::atoi(argv[i + 1]));
    else if (k == "--rate-hz")
      rate_hz = std::atof(argv[i + 1]);
    else if (k == "--seconds")
      seconds = std::atof(argv[i + 1]);
  }
  UseProjectConfigUnlessSet();
  Participant p(domain, "hostile");
  // keep-all: the topic is keyless, and a keep-last writer flooding at 10 kHz drops its oldest
  // unacknowledged samples (the unknown agent's among them) once `depth` newer ones are written
  Writer<HeadingCommand> w(p, qos::HeadingCommand().Reliable(std::chrono::seconds(1)).KeepAll());
  // one reader: the pond's command router (it hands each command to its agent by agent_id)
  if (!w.WaitForSubscriptions(1, std::chrono::seconds(20))) {
    std::fprintf(stderr, "hostile: only %u readers matched\n", w.MatchedSubscriptions());
    return 1;
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  long sent = 0;
  auto send = [&](uint32_t id, uint32_t seq, double heading) {
    HeadingCommand c{};
    c.agent_id = id;
    c.seq = seq;
    c.heading_rad = heading;
    c.enable = true;
    w.Write(c);
    ++sent;
  };
  send(0, 4000000000u, nan);   // NaN with a huge sequence number
  send(1, 4000000001u, inf);   // +inf
  send(1, 4000000002u, -inf);  // -inf
  send(99999, 1, 1.0);         // an agent that does not exist
  send(2, 0, 3.0);             // a stale sequence number (the server is far past 0)
  const auto start = std::chrono::steady_clock::now();
  const auto period = std::chrono::duration<double>(1.0 / rate_hz);
  auto next = start;
  uint32_t seq = 4100000000u;
  while (std::chrono::steady_clock::now() - start < std::chrono::duration<double>(seconds)) {
    send(seq % agents, seq, nan);
    ++seq;
    next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
    std::this_thread::sleep_until(next);
  }
  const double took =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("hostile: sent %ld commands, flood at %.0f Hz for %.1f s\n", sent,
              static_cast<double>(sent - 5) / took, took);
  return 0;
}
