#include "mission_args.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "mission/clock_limits.h"
#include "mission/load_mission.h"
#include "mission/serve_address.h"

namespace swima::cli {

namespace {

// --serve and --foxglove: refused here with exit 2 (mission/serve_address.h says why), not by
// the server process once the run has started
CLI::Validator AddressValidator(bool or_off) {
  return CLI::Validator(
      [or_off](const std::string& v) -> std::string {
        try {
          if (or_off)
            (void)mission::ParseServeAddressOrOff(v);
          else
            (void)mission::ParseServeAddress(v);
        } catch (const std::invalid_argument& e) {
          return e.what();
        }
        return "";
      },
      or_off ? "[ADDR:]PORT|off" : "[ADDR:]PORT", "listen address");
}

}  // namespace

void AddMissionOptions(CLI::App* cmd, MissionArgs& a, bool positional) {
  if (positional)
    cmd->add_option("mission", a.mission_file, "Mission file (YAML)")->capture_default_str();
  cmd->add_option("--seed", a.seed, "Random seed (overrides the mission's)");
  cmd->add_option("--agents", a.agents, "Number of agents (the mission's placement rule)")
      ->check(CLI::Range(static_cast<size_t>(1), static_cast<size_t>(100000)));
  cmd->add_option("--duration", a.duration_s, "Cap on simulated seconds")
      ->check(CLI::Range(0.0, 1e7));
  cmd->add_option("--realtime", a.realtime,
                  "Real-time mode, paced at X times the wall clock (default: lockstep)")
      ->check(CLI::Validator(
          [](const std::string& v) -> std::string {
            // the one range of mission/clock_limits.h (mission file, web UI, pond)
            double x = 0;
            if (!CLI::detail::lexical_cast(v, x)) return "not a number: " + v;
            if (x >= mission::kMinRealtimeFactor && x <= mission::kMaxRealtimeFactor) return "";
            return "a real-time factor must be in [" +
                   CLI::detail::to_string(mission::kMinRealtimeFactor) + ", " +
                   CLI::detail::to_string(mission::kMaxRealtimeFactor) + "], got " + v;
          },
          "FACTOR", "realtime range"));
  cmd->add_flag("--lockstep", a.lockstep,
                "Lockstep even where the mission file's clock says realtime")
      ->excludes("--realtime");
  // 1024: far above any core count this runs on, and a typo of 10^6 is refused
  cmd->add_option("--threads", a.threads,
                  "Worker threads of each process: the pond's agents, the server's map "
                  "(default: one per core)")
      ->check(CLI::Range(1u, 1024u));
  cmd->add_option("--out", a.out_dir, "Output directory")->capture_default_str();
  cmd->add_option("--domain", a.domain, "DDS domain id")->check(CLI::Range(0, 232));
  cmd->add_flag("--quiet", a.quiet, "No progress line");
  cmd->add_flag("--no-render", a.no_render, "No rendering (no screenshots, frames or UI stream)");
  cmd->add_option("--screenshot-every", a.screenshot_every_s,
                  "Write OUT/screenshots/ every S simulated seconds (0: only final.png)")
      ->check(CLI::Range(0.0, 1e7));
  cmd->add_option("--record", a.record,
                  "Record every DDS topic of the run to FILE.mcap (ros2 profile; Foxglove, "
                  "rosbag2); the mission file's outputs.record otherwise")
      ->type_name("FILE.mcap")
      ->check(CLI::Validator(
          [](const std::string& v) {
            return v.ends_with(".mcap") && v.size() > 5
                       ? std::string()
                       : "must be a file name ending in .mcap, got \"" + v + "\"";
          },
          "FILE.mcap", "mcap file"));
  cmd->add_option("--serve", a.serve,
                  "Serve the web UI at [ADDR:]PORT (default address 127.0.0.1; port 0: any free)")
      ->check(AddressValidator(false));
  cmd->add_option("--url-file", a.url_file,
                  "With --serve: write the UI's URL to FILE once listening");
  cmd->add_option("--foxglove", a.foxglove,
                  "Foxglove WebSocket server (live view in Foxglove / Lichtblick: every topic as "
                  "ROS 2 CDR, simulated time) at [ADDR:]PORT; default with --serve: the UI's "
                  "address and the next port (any free one with port 0); off: none; the "
                  "mission file's outputs.foxglove otherwise")
      ->type_name("[ADDR:]PORT|off")
      ->check(AddressValidator(true));
  cmd->add_option("--foxglove-url-file", a.foxglove_url_file,
                  "Write the Foxglove server's ws:// URL to FILE once listening")
      ->type_name("FILE");
  cmd->add_option("--secure", a.secure_dir,
                  "DDS Security: authenticate, check permissions and encrypt with the "
                  "credentials in DIR (scripts/make_security.sh; docs/security.md)")
      ->type_name("DIR");
  cmd->add_option("--fault", a.faults,
                  "Inject a fault, KIND[:AGENT][,ARG=VALUE...]@SECONDS (repeatable), e.g. "
                  "kill:3@270, brownout:1,duration_s=2@60, tracker_dropout@30; kinds and args as "
                  "in the mission file's faults (docs/mission_file.md)");
}

namespace {

// KIND[:AGENT][,ARG=VALUE...]@SECONDS -> a mission-file fault entry.
YAML::Node FaultNode(const std::string& spec) {
  auto bad = [&](const std::string& why) {
    return std::invalid_argument("--fault '" + spec + "': " + why +
                                 " (expected KIND[:AGENT][,ARG=VALUE...]@SECONDS)");
  };
  const auto at = spec.rfind('@');
  if (at == std::string::npos) throw bad("no @SECONDS");
  std::string head = spec.substr(0, at);
  double at_s = 0;
  try {
    size_t used = 0;
    at_s = std::stod(spec.substr(at + 1), &used);
    if (used != spec.size() - at - 1) throw bad("SECONDS is not a number");
  } catch (const std::logic_error&) {
    throw bad("SECONDS is not a number");
  }
  std::vector<std::string> parts;
  for (size_t p = 0;;) {
    const size_t c = head.find(',', p);
    parts.push_back(head.substr(p, c == std::string::npos ? std::string::npos : c - p));
    if (c == std::string::npos) break;
    p = c + 1;
  }
  YAML::Node n;
  const std::string& first = parts[0];
  const auto colon = first.find(':');
  n["kind"] = first.substr(0, colon);
  if (colon != std::string::npos) {
    const std::string agent = first.substr(colon + 1);
    if (agent.empty() || agent.find_first_not_of("0123456789") != std::string::npos)
      throw bad("AGENT must be a whole number");
    n["agent"] = std::stoul(agent);
  }
  n["at_s"] = at_s;
  for (size_t i = 1; i < parts.size(); ++i) {
    const auto eq = parts[i].find('=');
    if (eq == std::string::npos || eq == 0) throw bad("'" + parts[i] + "' is not ARG=VALUE");
    try {
      n["args"][parts[i].substr(0, eq)] = std::stod(parts[i].substr(eq + 1));
    } catch (const std::logic_error&) {
      throw bad("the value of " + parts[i].substr(0, eq) + " is not a number");
    }
  }
  return n;
}

}  // namespace

std::string ResolveMissionPath(const std::string& file) {
  // the default mission is found from anywhere: next to the build's source tree
  if (file == kDefaultMission && !std::filesystem::exists(file))
    return std::string(SWIMA_SOURCE_DIR) + "/" + kDefaultMission;
  return file;
}

std::string MissionText(const MissionArgs& args) {
  const std::string file = ResolveMissionPath(args.mission_file);
  if (args.faults.empty()) {
    std::ifstream in(file, std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!in && !in.eof()) throw mission::MissionError(file, 0, 0, "", "cannot read mission file");
    return text;
  }
  YAML::Node root = YAML::LoadFile(file);
  for (const auto& f : args.faults) root["faults"].push_back(FaultNode(f));
  YAML::Emitter out;
  out << root;
  return out.c_str();
}

mission::Mission LoadWithOverrides(const MissionArgs& args) {
  MissionArgs a = args;
  a.mission_file = ResolveMissionPath(args.mission_file);
  mission::Mission m = mission::LoadMission(a.mission_file);
  if (!a.faults.empty()) {
    // the file is valid; add the command line's faults and let the loader check them
    m = mission::ParseMission(MissionText(a), a.mission_file + " with --fault");
    m.source_file = a.mission_file;
  }
  if (a.seed) m.seed = *a.seed;
  if (a.agents) m = mission::WithAgentCount(std::move(m), *a.agents);
  if (a.duration_s) m.end.max_time_s = *a.duration_s;
  if (a.no_render) m.outputs.render = false;
  if (a.screenshot_every_s) m.outputs.screenshot_every_s = *a.screenshot_every_s;
  // the flag names a file from the working directory (the mission file's, from --out)
  if (!a.record.empty()) m.outputs.record = std::filesystem::absolute(a.record).string();
  if (!a.foxglove.empty()) m.outputs.foxglove = a.foxglove;
  if (a.realtime > 0) {
    m.clock.mode = mission::ClockMode::kRealtime;
    m.clock.realtime_factor = a.realtime;
  }
  if (a.lockstep) m.clock.mode = mission::ClockMode::kLockstep;
  return m;
}

double RealtimeFactor(const mission::Mission& m) {
  return m.clock.mode == mission::ClockMode::kRealtime ? m.clock.realtime_factor : 0.0;
}

std::vector<std::string> ForwardedFlags(const MissionArgs& a) {
  std::vector<std::string> f = {ResolveMissionPath(a.mission_file), "--out", a.out_dir, "--domain",
                                std::to_string(a.domain)};
  if (a.seed) f.insert(f.end(), {"--seed", std::to_string(*a.seed)});
  if (a.agents) f.insert(f.end(), {"--agents", std::to_string(*a.agents)});
  if (a.duration_s) f.insert(f.end(), {"--duration", std::to_string(*a.duration_s)});
  if (a.realtime > 0) f.insert(f.end(), {"--realtime", std::to_string(a.realtime)});
  if (a.lockstep) f.push_back("--lockstep");
  if (a.threads) f.insert(f.end(), {"--threads", std::to_string(*a.threads)});
  if (a.quiet) f.push_back("--quiet");
  for (const auto& fault : a.faults) f.insert(f.end(), {"--fault", fault});
  if (a.no_render) f.push_back("--no-render");
  if (!a.secure_dir.empty()) f.insert(f.end(), {"--secure", a.secure_dir});
  if (a.screenshot_every_s)
    f.insert(f.end(), {"--screenshot-every", std::to_string(*a.screenshot_every_s)});
  if (!a.record.empty())
    f.insert(f.end(), {"--record", std::filesystem::absolute(a.record).string()});
  return f;
}

}  // namespace swima::cli
