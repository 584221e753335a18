// dds_probe: one process of the multi-process discovery test. Publishes a StepAck with its
// id (step 0 while looking, 1 once it has heard from all), and exits 0 once every one of the
// `--expect` processes (ids 0..N-1) has said step 1, or 1 after `--timeout` seconds.
//   dds_probe --domain D --id I --expect N --timeout S
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>
#include <thread>
#include <vector>

#include "dds/participant.h"
#include "dds/project_config.h"
#include "dds/reader.h"
#include "dds/writer.h"

namespace {

struct Args {
  uint32_t domain = 0;
  uint32_t id = 0;
  uint32_t expect = 2;
  double timeout_s = 20.0;
};

Args Parse(int argc, char** argv) {
  Args args;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i];
    const char* value = argv[i + 1];
    if (key == "--domain") {
      args.domain = static_cast<uint32_t>(std::strtoul(value, nullptr, 10));
    } else if (key == "--id") {
      args.id = static_cast<uint32_t>(std::strtoul(value, nullptr, 10));
    } else if (key == "--expect") {
      args.expect = static_cast<uint32_t>(std::strtoul(value, nullptr, 10));
    } else if (key == "--timeout") {
      args.timeout_s = std::strtod(value, nullptr);
    } else {
      throw std::invalid_argument("dds_probe: unknown option " + key);
    }
  }
  return args;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace std::chrono;
  try {
    const Args args = Parse(argc, argv);
    swima::dds::UseProjectConfigUnlessSet();
    const auto start = steady_clock::now();
    swima::dds::Participant participant(args.domain, "dds_probe-" + std::to_string(args.id));
    // the topic is keyless: every probe's words share one history, and the others' repeated
    // "looking" must not replace a probe's last "seen all" (writer and reader alike: one
    // participant's topic has one QoS)
    const swima::dds::Qos qos = swima::dds::qos::StepAck().KeepLast(1024);
    swima::dds::Writer<swima::dds::StepAck> writer(participant, qos);
    swima::dds::Reader<swima::dds::StepAck> reader(participant, qos);

    std::vector<uint64_t> state(args.expect, 0);  // 0 unseen, 1 looking, 2 has seen all
    const auto deadline = start + duration<double>(args.timeout_s);
    bool seen_all = false;
    while (steady_clock::now() < deadline) {
      writer.Write(swima::dds::StepAck{args.id, seen_all ? 1u : 0u, false});
      reader.WaitForData(milliseconds(100));
      for (const auto& s : reader.Take()) {
        if (!s.valid() || s.data().participant_id >= args.expect) continue;
        uint64_t& st = state[s.data().participant_id];
        st = std::max<uint64_t>(st, s.data().step + 1);
      }
      seen_all = true;
      bool all_done = true;
      for (uint64_t st : state) {
        seen_all = seen_all && st >= 1;
        all_done = all_done && st >= 2;
      }
      if (all_done) {
        writer.Write(swima::dds::StepAck{args.id, 1, false});
        std::this_thread::sleep_for(milliseconds(300));  // let the others hear our last word
        std::printf("{\"id\":%u,\"all_seen_s\":%.3f}\n", args.id,
                    duration<double>(steady_clock::now() - start).count());
        return 0;
      }
    }
    uint32_t seen = 0;
    for (uint64_t st : state) seen += st >= 1 ? 1 : 0;
    std::printf("{\"id\":%u,\"timeout\":true,\"seen\":%u}\n", args.id, seen);
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dds_probe: %s\n", e.what());
    return 2;
  }
}
