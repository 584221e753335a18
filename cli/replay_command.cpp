#include "replay_command.h"

#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "dds/swima_dds.h"
#include "mcap/reader.h"
#include "mission/load_mission.h"
#include "mission_args.h"
#include "mission_metadata.h"
#include "mission_server/server.h"
#include "recorded_steps.h"
#include "recorder/player.h"
#include "replay_serve.h"

namespace swima::cli {
namespace {

struct ReplayArgs {
  std::string file;
  recorder::PlayOptions play;
  uint32_t domain = 0;
  bool quiet = false;
  std::string final_png;     // --final-png: the run's final frame from the recorded inputs
  ReplayServeOptions serve;  // --serve: the web UI with a time slider instead of DDS
  // --mission M.yaml and --seed / --agents / --duration: the run's mission; without --mission,
  // the recording's own (its swarm_mission metadata), the others overriding its values
  MissionArgs mission = [] {
    MissionArgs m;
    m.mission_file.clear();
    return m;
  }();
};

// A file that cannot be replayed is the user's input, like a bad mission file: one line, exit 2.
[[noreturn]] void Refuse(const std::string& file, const std::string& what) {
  std::cerr << "swarm replay: " << file << ": " << what << "\n";
  throw CLI::RuntimeError(2);
}

void PrintFigures(const ReplayArgs& a, const recorder::PlayFigures& f) {
  std::printf(
      "replayed %llu messages, t = %.3f..%.3f s, on domain %u (%u readers matched at "
      "the start)\n",
      static_cast<unsigned long long>(f.messages), f.first_s, f.last_s, a.domain,
      f.readers_matched);
  for (const auto& [topic, n] : f.sent)
    std::printf("  %-26s %llu\n", topic.c_str(), static_cast<unsigned long long>(n));
}

// The mission the recording was made of, as a lockstep run: --mission, else the file's own.
mission::Mission RecordedMission(const ReplayArgs& a, const mcap::Reader& reader) {
  if (!a.mission.mission_file.empty()) {
    MissionArgs ma = a.mission;
    ma.lockstep = true;
    return LoadWithOverrides(ma);
  }
  const mcap::Metadata* meta = reader.FindMetadata(kMissionMetadataName);
  if (!meta)
    Refuse(a.file, std::string("no ") + kMissionMetadataName +
                       " metadata (recorded by an older swarm?): give the run's --mission M.yaml");
  mission::Mission m;
  try {
    m = MissionFromMetadata(meta->metadata, a.file);
  } catch (const std::invalid_argument& e) {
    Refuse(a.file, e.what());
  }
  if (a.mission.seed) m.seed = *a.mission.seed;
  if (a.mission.agents) m = mission::WithAgentCount(std::move(m), *a.mission.agents);
  if (a.mission.duration_s) m.end.max_time_s = *a.mission.duration_s;
  m.clock.mode = mission::ClockMode::kLockstep;
  return m;
}

// The final frame as the run's server rendered it (server.h WriteRecordedFinalPng).
void RenderFinal(const ReplayArgs& a, const mcap::Reader& reader) {
  const mission::Mission m = RecordedMission(a, reader);
  RecordedSteps recorded;
  try {
    recorded = StepsOf(reader);
  } catch (const std::invalid_argument& e) {
    Refuse(a.file, e.what());
  }
  for (const auto& step : recorded.steps)
    for (const auto& p : step.poses)
      if (p.agent_id >= m.agents.count)
        throw std::invalid_argument(a.file + " has agent " + std::to_string(p.agent_id) + "; " +
                                    m.name + " has " + std::to_string(m.agents.count) +
                                    " agents (give the run's --agents)");
  server::ServerOptions o;
  o.domain_id = a.domain;
  o.quiet = true;
  server::WriteRecordedFinalPng(m, o, recorded.steps, recorded.end_time_s, a.final_png);
  if (!a.quiet)
    std::printf("final frame: %s (t = %.3f s, %zu steps)\n", a.final_png.c_str(),
                recorded.end_time_s, recorded.steps.size());
}

// The web UI of the recording (replay_serve.h), once every recorded input has been decoded
// (a damaged payload is refused here, before anything is served).
void Serve(const ReplayArgs& a, const mcap::Reader& reader) {
  const mission::Mission m = RecordedMission(a, reader);
  try {
    (void)StepsOf(reader);
  } catch (const std::invalid_argument& e) {
    Refuse(a.file, e.what());
  }
  ReplayServeOptions o = a.serve;
  o.realtime = a.play.realtime;
  o.from_s = a.play.from_s;
  o.quiet = a.quiet;
  ServeReplay(m, reader, a.file, o);
}

void Replay(const ReplayArgs& a) {
  if (a.play.to_s < a.play.from_s)
    throw std::invalid_argument("--to " + std::to_string(a.play.to_s) + " is before --from " +
                                std::to_string(a.play.from_s));
  dds::UseProjectConfigUnlessSet();
  std::unique_ptr<mcap::Reader> reader;
  try {
    reader = std::make_unique<mcap::Reader>(mcap::Reader::Open(a.file));
  } catch (const mcap::ReadError& e) {
    Refuse(a.file, e.what());
  }
  if (!a.serve.serve.empty()) {
    if (!a.final_png.empty()) RenderFinal(a, *reader);
    return Serve(a, *reader);
  }
  std::unique_ptr<recorder::Player> player;
  try {
    player = std::make_unique<recorder::Player>(*reader, a.domain);
  } catch (const recorder::PlayError& e) {
    Refuse(a.file, e.what());
  }
  for (const std::string& topic : player->skipped())
    std::cerr << "swarm replay: " << topic << ": not a swarm topic, left out\n";
  const recorder::PlayFigures figures = player->Play(a.play);
  if (!a.quiet) PrintFigures(a, figures);
  if (!a.final_png.empty()) RenderFinal(a, *reader);
}

}  // namespace

void AddReplayCommand(CLI::App& app) {
  auto a = std::make_shared<ReplayArgs>();
  auto* cmd = app.add_subcommand(
      "replay",
      "Publish a recorded run (swarm run --record) on DDS again, with its timing, or show it "
      "in the web UI with a time slider (--serve)");
  cmd->add_option("file", a->file, "MCAP file")->required();
  cmd->add_option("--realtime", a->play.realtime,
                  "Simulated seconds per wall second (0: as fast as possible)")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
  cmd->add_option("--from", a->play.from_s, "First simulated second to replay")
      ->check(CLI::Range(0.0, 1e9));
  auto* to =
      cmd->add_option("--to", a->play.to_s, "Last simulated second to replay (not with --serve)")
          ->check(CLI::Range(0.0, 1e9));
  cmd->add_option("--domain", a->domain, "DDS domain id")->check(CLI::Range(0, 232));
  cmd->add_option("--wait-readers", a->play.wait_readers,
                  "Before the first message, wait up to 10 s for this many matched readers");
  cmd->add_flag("--quiet", a->quiet, "No summary");
  cmd->add_option("--final-png", a->final_png,
                  "Then render the run's final frame (its final.png) from the recorded poses "
                  "and telemetry, of a lockstep run");
  auto* serve = cmd->add_option("--serve", a->serve.serve,
                                "Serve the web UI of the recording at [ADDR:]PORT instead of "
                                "publishing on DDS: frames from the recorded poses, a time "
                                "slider to seek, play/pause at --realtime (from --from)")
                    ->excludes(to);
  cmd->add_option("--url-file", a->serve.url_file,
                  "With --serve: write the UI's URL to FILE once listening")
      ->needs(serve);
  // the mission: the recording's own (its swarm_mission metadata) unless --mission
  const char* const which = "With --final-png or --serve: the run's ";
  std::vector<CLI::Option*> mission_options = {
      cmd->add_option("--mission", a->mission.mission_file,
                      std::string(which) + "mission (default: the recording's own)"),
      cmd->add_option("--seed", a->mission.seed, std::string(which) + "--seed"),
      cmd->add_option("--agents", a->mission.agents, std::string(which) + "--agents"),
      cmd->add_option("--duration", a->mission.duration_s, std::string(which) + "--duration")};
  cmd->callback([a, mission_options]() {
    for (const CLI::Option* o : mission_options)
      if (o->count() > 0 && a->final_png.empty() && a->serve.serve.empty())
        throw std::invalid_argument("swarm replay: " + o->get_name() +
                                    " is for --final-png or --serve");
    Replay(*a);
  });
}

}  // namespace swima::cli
