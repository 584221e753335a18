// The clock, pollution, end, outputs and faults sections.
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "mission/clock_limits.h"
#include "mission/detail/parse_sections.h"
#include "mission/load_mission.h"
#include "mission/placement.h"
#include "mission/serve_address.h"

namespace swima::mission::detail {

using namespace std::string_literals;
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMaxTimeS = 1e7;      // about 116 days
constexpr double kMaxGridCells = 5e7;  // advection-diffusion grid
// A screenshot at most every pond step (0.1 s, the lockstep clock): a shorter period cannot be
// honoured, and one below the clock's resolution never advances (1e-300 stalled the count).
constexpr double kMinScreenshotEveryS = 0.1;
// telemetry.csv's rows come once per pond step (0.1 s) at most, for the same reason; thinning
// to a row a day (86,400 s) is as sparse as a survey's battery (hours) makes useful.
constexpr double kMinTelemetryEveryS = 0.1;
constexpr double kMaxTelemetryEveryS = 86400.0;
// Each checkpoint rereads the log written since the last one and rewrites the compacted part:
// more often than every 10 s (100 pond steps) it rewrites more than it saves.
constexpr double kMinLogCheckpointEveryS = 10.0;

PollutionSource ParseSource(const Field& field, std::size_t index, const PondConfig& pond) {
  PollutionSource s;
  s.name = "source"s + std::to_string(index);
  const MapFields m = field.Map({"name", "position", "strength", "spread_m", "start_s", "stop_s"});
  if (auto f = m.Get("name")) {
    s.name = f->Text();
    if (s.name.empty()) f->Fail("the name must not be empty");
  }
  const Field position = m.Require("position");
  s.position_m = position.Point();
  if (const auto why = WhyPositionBlocked(pond, s.position_m, 0.0)) {
    position.Fail("source '"s + s.name + "' at " + FormatPoint(s.position_m) + " is " + *why);
  }
  if (auto f = m.Get("strength")) s.strength = f->NonNegative(1e9);
  if (auto f = m.Get("spread_m")) s.spread_m = f->Positive(1e4);
  if (auto f = m.Get("start_s")) s.start_s = f->NonNegative(kMaxTimeS);
  if (auto f = m.Get("stop_s")) {
    s.stop_s = f->Positive(kMaxTimeS);
    if (!(s.stop_s > s.start_s)) {
      f->Fail("stop_s ("s + FormatNumber(s.stop_s) + ") must be after start_s (" +
              FormatNumber(s.start_s) + ")");
    }
  }
  return s;
}

SensorConfig ParseSensor(const Field& field) {
  SensorConfig s;
  const MapFields m = field.Map({"sample_rate_hz", "noise_std", "response_time_s"});
  if (auto f = m.Get("sample_rate_hz")) {
    s.sample_rate_hz = f->AtLeast(kMinSampleRateHz, 1000.0, kRateReason);
  }
  if (auto f = m.Get("noise_std")) s.noise_std = f->NonNegative(1e9);
  if (auto f = m.Get("response_time_s")) s.response_time_s = f->NonNegative(3600.0);
  return s;
}

// --- faults ------------------------------------------------------------------------------
enum class AgentUse { kRequired, kOptional, kForbidden };

struct ArgSpec {
  const char* name;
  double default_value;  // NaN: required
  double lo;
  double hi;
  bool lo_exclusive;
  bool integer;
};

// The kind's arguments in the order of KindSpec::args.
using ArgValues = std::vector<double>;

struct KindSpec {
  const char* name;
  AgentUse agent;
  std::vector<ArgSpec> args;
  FaultEffect (*make)(const ArgValues& args);
  ArgValues (*values)(const FaultEffect& effect);  // make's inverse, for FaultArguments
};

// In FaultKind's (and FaultEffect's) order: FaultArguments indexes it by the variant's index.
const std::vector<KindSpec>& KindSpecs() {
  constexpr double kRequired = std::numeric_limits<double>::quiet_NaN();
  static const std::vector<KindSpec> specs = {
      {"kill",
       AgentUse::kRequired,
       {},
       [](const ArgValues&) -> FaultEffect { return Kill{}; },
       [](const FaultEffect&) { return ArgValues{}; }},
      {"brownout",
       AgentUse::kRequired,
       {{"duration_s", 0.05, 0.0, 60.0, true, false}},
       [](const ArgValues& a) -> FaultEffect { return Brownout{a[0]}; },
       [](const FaultEffect& e) { return ArgValues{std::get<Brownout>(e).duration_s}; }},
      {"wire_burnout",
       AgentUse::kRequired,
       {{"tail", 1.0, 1.0, 2.0, false, true}},
       [](const ArgValues& a) -> FaultEffect { return WireBurnout{static_cast<int>(a[0])}; },
       [](const FaultEffect& e) {
         return ArgValues{static_cast<double>(std::get<WireBurnout>(e).tail)};
       }},
      {"firmware_hang",
       AgentUse::kRequired,
       {{"duration_s", kInf, 0.0, kMaxTimeS, true, false}},
       [](const ArgValues& a) -> FaultEffect { return FirmwareHang{a[0]}; },
       [](const FaultEffect& e) { return ArgValues{std::get<FirmwareHang>(e).duration_s}; }},
      {"tracker_dropout",
       AgentUse::kOptional,
       {{"duration_s", 5.0, 0.0, kMaxTimeS, true, false}},
       [](const ArgValues& a) -> FaultEffect { return TrackerDropout{a[0]}; },
       [](const FaultEffect& e) { return ArgValues{std::get<TrackerDropout>(e).duration_s}; }},
      {"dds_loss",
       AgentUse::kOptional,
       {{"duration_s", kInf, 0.0, kMaxTimeS, true, false},
        {"loss_fraction", 1.0, 0.0, 1.0, false, false}},
       [](const ArgValues& a) -> FaultEffect {
         return DdsLoss{a[0], a[1]};
       },
       [](const FaultEffect& e) {
         const auto& f = std::get<DdsLoss>(e);
         return ArgValues{f.duration_s, f.loss_fraction};
       }},
      {"dds_delay",
       AgentUse::kOptional,
       {{"duration_s", kInf, 0.0, kMaxTimeS, true, false},
        {"delay_s", kRequired, 0.0, 60.0, true, false}},
       [](const ArgValues& a) -> FaultEffect {
         return DdsDelay{a[1], a[0]};
       },
       [](const FaultEffect& e) {
         const auto& f = std::get<DdsDelay>(e);
         return ArgValues{f.duration_s, f.delay_s};
       }},
      {"server_crash",
       AgentUse::kForbidden,
       {{"restart_after_s", kInf, 0.0, kMaxTimeS, true, false}},
       [](const ArgValues& a) -> FaultEffect { return ServerCrash{a[0]}; },
       [](const FaultEffect& e) { return ArgValues{std::get<ServerCrash>(e).restart_after_s}; }},
  };
  return specs;
}

double ParseArg(const Field& f, const ArgSpec& spec) {
  const double v = spec.integer ? static_cast<double>(f.Integer(static_cast<std::int64_t>(spec.lo),
                                                                static_cast<std::int64_t>(spec.hi)))
                                : f.NumberIn(spec.lo, spec.hi);
  if (spec.lo_exclusive && !(v > spec.lo)) {
    f.Fail("must be greater than "s + FormatNumber(spec.lo) + ", got " + FormatNumber(v));
  }
  return v;
}

FaultEffect ParseArgs(const Field& field, const KindSpec& spec, const Field& fault_field) {
  ArgValues args;
  if (spec.args.empty()) {
    if (!field.IsNull() && !(field.node().IsMap() && field.node().size() == 0)) {
      field.Fail(std::string("fault kind '") + spec.name + "' takes no args");
    }
    return spec.make(args);
  }
  std::vector<std::string_view> names;
  for (const ArgSpec& a : spec.args) names.emplace_back(a.name);
  const MapFields m = field.Map(names);
  for (const ArgSpec& a : spec.args) {
    if (const auto f = m.Get(a.name)) {
      args.push_back(ParseArg(*f, a));
    } else if (std::isnan(a.default_value)) {
      fault_field.FailAt(field.path() + "." + a.name,
                         std::string("fault kind '") + spec.name + "' needs args." + a.name);
    } else {
      args.push_back(a.default_value);
    }
  }
  return spec.make(args);
}

}  // namespace

ClockConfig ParseClock(const Field& field) {
  ClockConfig c;
  const MapFields m = field.Map({"mode", "realtime_factor", "physics_dt_s"});
  if (auto f = m.Get("mode")) {
    c.mode = f->Choice({"lockstep", "realtime"}) == "lockstep" ? ClockMode::kLockstep
                                                               : ClockMode::kRealtime;
  }
  if (auto f = m.Get("realtime_factor")) {
    c.realtime_factor = f->AtLeast(kMinRealtimeFactor, kMaxRealtimeFactor,
                                   "below it the pond's pacing overflows its clock");
  }
  if (auto f = m.Get("physics_dt_s")) c.physics_dt_s = f->Positive(0.1);
  return c;
}

PollutionConfig ParsePollution(const Field& field, const PondConfig& pond) {
  PollutionConfig p;
  const MapFields m = field.Map(
      {"model", "sources", "diffusivity_m2_s", "grid_resolution_m", "background", "sensor"});
  if (auto f = m.Get("model")) {
    p.model = f->Choice({"plume", "advection_diffusion"}) == "plume"
                  ? PollutionModel::kPlume
                  : PollutionModel::kAdvectionDiffusion;
  }
  if (auto sources = m.Get("sources")) {
    std::set<std::string> names;
    std::size_t index = 0;
    for (const Field& item : sources->Items(kMaxSources)) {
      PollutionSource s = ParseSource(item, index++, pond);
      if (!names.insert(s.name).second) {
        item.Fail("another source is already named '"s + s.name + "'");
      }
      p.sources.push_back(std::move(s));
    }
  }
  if (auto f = m.Get("diffusivity_m2_s")) p.diffusivity_m2_s = f->Positive(100.0);
  if (auto f = m.Get("grid_resolution_m")) {
    p.grid_resolution_m = f->Positive(1e4);
    const geom::Box box = geom::BoundingBox(pond.boundary);
    const double cells = std::ceil((box.max.x - box.min.x) / p.grid_resolution_m) *
                         std::ceil((box.max.y - box.min.y) / p.grid_resolution_m);
    if (cells > kMaxGridCells) {
      f->Fail("a "s + FormatNumber(p.grid_resolution_m) + " m grid over this pond has " +
              FormatNumber(cells) + " cells (at most " + FormatNumber(kMaxGridCells) +
              "); use a coarser grid_resolution_m");
    }
  }
  if (auto f = m.Get("background")) p.background = f->NonNegative(1e9);
  if (auto f = m.Get("sensor")) p.sensor = ParseSensor(*f);
  return p;
}

EndConfig ParseEnd(const Field& field) {
  EndConfig e;
  const MapFields m = field.Map({"max_time_s", "when_survey_complete", "when_batteries_empty"});
  if (auto f = m.Get("max_time_s")) e.max_time_s = f->Positive(kMaxTimeS);
  if (auto f = m.Get("when_survey_complete")) e.when_survey_complete = f->Bool();
  if (auto f = m.Get("when_batteries_empty")) e.when_batteries_empty = f->Bool();
  return e;
}

OutputConfig ParseOutputs(const Field& field) {
  OutputConfig o;
  const MapFields m =
      field.Map({"screenshot_every_s", "telemetry_every_s", "log_checkpoint_every_s", "frame_width",
                 "frame_height", "render", "record", "foxglove"});
  if (auto f = m.Get("screenshot_every_s")) {
    o.screenshot_every_s = f->NonNegative(kMaxTimeS);
    if (o.screenshot_every_s > 0.0 && o.screenshot_every_s < kMinScreenshotEveryS) {
      f->Fail("must be 0 (none) or at least "s + FormatNumber(kMinScreenshotEveryS) +
              " s (one per pond step), got " + FormatNumber(o.screenshot_every_s));
    }
  }
  if (auto f = m.Get("telemetry_every_s")) {
    o.telemetry_every_s = f->NonNegative(kMaxTelemetryEveryS);
    if (o.telemetry_every_s > 0.0 && o.telemetry_every_s < kMinTelemetryEveryS) {
      f->Fail("must be 0 (every pond step) or at least "s + FormatNumber(kMinTelemetryEveryS) +
              " s (one per pond step), got " + FormatNumber(o.telemetry_every_s));
    }
  }
  if (auto f = m.Get("log_checkpoint_every_s")) {
    o.log_checkpoint_every_s = f->NonNegative(kMaxTimeS);
    if (o.log_checkpoint_every_s > 0.0 && o.log_checkpoint_every_s < kMinLogCheckpointEveryS) {
      f->Fail("must be 0 (never) or at least "s + FormatNumber(kMinLogCheckpointEveryS) +
              " s (100 pond steps), got " + FormatNumber(o.log_checkpoint_every_s));
    }
  }
  if (auto f = m.Get("frame_width")) o.frame_width = static_cast<int>(f->Integer(16, 8192));
  if (auto f = m.Get("frame_height")) o.frame_height = static_cast<int>(f->Integer(16, 8192));
  if (auto f = m.Get("render")) o.render = f->Bool();
  if (auto f = m.Get("record")) {
    o.record = f->Text();
    if (!o.record.ends_with(".mcap") || o.record.size() <= 5)
      f->Fail("must be a file name ending in .mcap, got \"" + o.record + "\"");
  }
  if (auto f = m.Get("foxglove")) {
    o.foxglove = f->Text();
    try {
      (void)ParseServeAddressOrOff(o.foxglove);
    } catch (const std::invalid_argument& e) {
      f->Fail(e.what());
    }
  }
  return o;
}

std::string FaultAgentProblem(const Fault& fault, std::size_t agent_count) {
  if (!fault.agent || *fault.agent < agent_count) return "";
  return "agent "s + std::to_string(*fault.agent) + " does not exist: the mission has " +
         std::to_string(agent_count) + " agents (0 to " + std::to_string(agent_count - 1) + ")";
}

std::vector<Fault> ParseFaults(const Field& field, std::size_t agent_count, double max_time_s) {
  std::vector<Fault> faults;
  for (const Field& item : field.Items(kMaxFaults)) {
    Fault fault;
    fault.mark = item.mark();
    const MapFields m = item.Map({"kind", "agent", "at_s", "args"});
    const Field kind_field = m.Require("kind");
    const std::string kind =
        kind_field.Choice({"kill", "brownout", "wire_burnout", "firmware_hang", "tracker_dropout",
                           "dds_loss", "dds_delay", "server_crash"});
    const KindSpec* spec = nullptr;
    for (const KindSpec& s : KindSpecs()) {
      if (kind == s.name) spec = &s;
    }

    const auto agent = m.Get("agent");
    if (agent) {
      if (spec->agent == AgentUse::kForbidden) {
        agent->Fail("fault kind '"s + kind + "' is not per agent: remove 'agent'");
      }
      fault.agent =
          static_cast<std::size_t>(agent->Integer(0, static_cast<std::int64_t>(kMaxAgents) - 1));
      if (const std::string problem = FaultAgentProblem(fault, agent_count); !problem.empty()) {
        agent->Fail(problem);
      }
    } else if (spec->agent == AgentUse::kRequired) {
      m.Require("agent");  // throws
    }

    const Field at = m.Require("at_s");
    fault.at_s = at.NonNegative(kMaxTimeS);
    if (fault.at_s > max_time_s) {
      at.Fail("at "s + FormatNumber(fault.at_s) + " s the run has ended (end.max_time_s " +
              FormatNumber(max_time_s) + "); the fault would never happen");
    }

    const auto args = m.Get("args");
    const Field args_field =
        args ? *args : Field(&item.file(), YAML::Node(), item.path() + ".args");
    fault.effect = ParseArgs(args_field, *spec, item);
    faults.push_back(std::move(fault));
  }
  return faults;
}

}  // namespace swima::mission::detail

namespace swima::mission {

std::vector<FaultArgument> FaultArguments(const Fault& fault) {
  const detail::KindSpec& spec = detail::KindSpecs()[fault.effect.index()];
  const detail::ArgValues values = spec.values(fault.effect);
  std::vector<FaultArgument> out;
  for (std::size_t i = 0; i < spec.args.size(); ++i) out.push_back({spec.args[i].name, values[i]});
  std::sort(out.begin(), out.end(),
            [](const FaultArgument& a, const FaultArgument& b) { return a.name < b.name; });
  return out;
}

}  // namespace swima::mission
