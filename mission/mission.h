// What a mission file defines: constant configuration in SI units (metres, seconds,
// radians). Every field has the default documented in docs/mission_file.md; the loader
// (mission/load_mission.h) fills them, validates them and throws MissionError on bad input.
// Nothing here changes during a run: run state lives with the simulator and the server.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "geom/ccw_polygon.h"
#include "geom/polygon.h"

namespace swima::mission {

// Where something came from in the mission file (1-based; 0 when unknown).
struct SourceMark {
  int line = 0;
  int column = 0;
};

// --- clock -------------------------------------------------------------------------------
enum class ClockMode {
  kLockstep,  // as fast as the machine allows, every process stepping together
  kRealtime,  // paced against the wall clock by realtime_factor
};

struct ClockConfig {
  ClockMode mode = ClockMode::kLockstep;
  double realtime_factor = 1.0;        // simulated seconds per wall second (realtime mode)
  std::optional<double> physics_dt_s;  // world step; absent: the world chooses
};

// --- pond --------------------------------------------------------------------------------
struct Obstacle {
  std::string name;          // "obstacle<i>" when the file gives none
  geom::CcwPolygon polygon;  // simple, inside the pond
};

// The overhead tracker that measures every agent's pose (the paper's overhead camera).
struct TrackerConfig {
  double rate_hz = 20.0;
  double position_noise_m = 0.002;    // standard deviation per axis
  double heading_noise_rad = 0.0175;  // standard deviation (1 degree)
  double latency_s = 0.05;
};

struct PondConfig {
  geom::CcwPolygon boundary;  // simple
  std::vector<Obstacle> obstacles;
  std::optional<geom::Polygon> start_area;  // where `grid` placement puts agents by default
  geom::Vec2 current_m_s;                   // uniform water current; {0, 0} when still
  TrackerConfig tracker;
};

// --- agents ------------------------------------------------------------------------------
struct StartPose {
  geom::Vec2 position_m;
  double heading_rad = 0.0;  // 0 = +x, counter-clockwise positive
};

enum class PlacementRule {
  kGrid,      // a square lattice inside an area
  kLine,      // evenly spaced on the segment from line_from_m to line_to_m (ends included)
  kExplicit,  // the listed poses, in order
};

struct Placement {
  PlacementRule rule = PlacementRule::kGrid;
  // grid: the area to fill; absent: pond.start_area, or the whole pond without one.
  std::optional<geom::Polygon> area;
  // grid: lattice spacing; absent: the largest spacing that fits the requested count.
  std::optional<double> spacing_m;
  geom::Vec2 line_from_m;        // line
  geom::Vec2 line_to_m;          // line
  std::vector<StartPose> poses;  // explicit
  double heading_rad = 0.0;      // grid and line: every agent's initial heading
  double clearance_m = 0.05;     // minimum distance from walls and obstacles
  double min_spacing_m = 0.06;   // minimum distance between agents
  SourceMark mark;               // agents.placement in the file, for later messages
};

// Overrides of the paper's Table I (Section III-A). Absent: the firmware's default.
struct FirmwareOverrides {
  std::optional<double> c_e;     // heading estimator constant (eq. 1), [0, 1]
  std::optional<double> u_max;   // maximum duty cycle, (0, 1]
  std::optional<double> c_p;     // proportional gain, per radian
  std::optional<double> c_i;     // integral gain, per radian-second
  std::optional<double> c_1;     // actuator mapping constant for tail 1 (eq. 4)
  std::optional<double> c_2;     // actuator mapping constant for tail 2 (eq. 4)
  std::optional<double> t_s_s;   // controller sampling time, seconds (key `t_s`)
  std::optional<double> f_a_hz;  // actuation (PWM) frequency
  // the link failsafe (not in the paper): hold the last heading after this long without a
  // valid command (0: no failsafe), then stop the tails this much later
  std::optional<double> failsafe_hold_s;
  std::optional<double> failsafe_stop_s;
};

struct AgentsConfig {
  std::size_t count = 0;  // agents in the file; WithAgentCount overrides it
  Placement placement;
  double battery_capacity_mah = 14.0;
  FirmwareOverrides firmware;
  bool ideal_regulator = false;  // true: no dropout, the whole charge is usable
};

// --- pollution ---------------------------------------------------------------------------
enum class PollutionModel {
  kPlume,               // steady Gaussian plumes, carried by the current
  kAdvectionDiffusion,  // a concentration grid stepped in time
};

struct PollutionSource {
  std::string name;
  geom::Vec2 position_m;
  // plume: peak concentration at the source; advection_diffusion: emission, units per second.
  double strength = 1.0;
  double spread_m = 0.1;  // Gaussian standard deviation of the plume / emission footprint
  double start_s = 0.0;
  double stop_s = std::numeric_limits<double>::infinity();  // infinity: never stops
};

struct SensorConfig {
  double sample_rate_hz = 10.0;
  double noise_std = 0.01;       // concentration units
  double response_time_s = 0.5;  // first-order lag
};

struct PollutionConfig {
  PollutionModel model = PollutionModel::kPlume;
  std::vector<PollutionSource> sources;
  double diffusivity_m2_s = 5e-4;
  double grid_resolution_m = 0.05;
  double background = 0.0;
  SensorConfig sensor;
};

// --- survey ------------------------------------------------------------------------------
struct SurveyConfig {
  geom::CcwPolygon region;  // inside the pond (pond inset by margin_m if absent)
  double margin_m = 0.1;
  double swath_m = 0.12;                        // lane spacing
  double reserve_fraction = 0.2;                // battery kept for the trip to the retrieval point
  std::optional<geom::Vec2> retrieval_point_m;  // absent: each agent returns to its start
  bool adaptive = true;                         // adaptive sampling after the lawnmower phase
  // wall-clock limit on the server's planning (and each re-plan); past it the run ends with an
  // error naming survey.plan_time_limit_s instead of stalling. 300 s is about 5x the planning of
  // the largest shipped survey (scale_pond, 10,000 agents) on a loaded 2-core machine.
  double plan_time_limit_s = 300.0;
};

// --- end conditions and outputs ----------------------------------------------------------
struct EndConfig {
  double max_time_s = 1800.0;
  bool when_survey_complete = true;
  bool when_batteries_empty = true;
};

struct OutputConfig {
  double screenshot_every_s = 60.0;  // 0: no periodic screenshots
  // telemetry.csv holds every agent's row at most this often (simulated s); 0: every pond step
  double telemetry_every_s = 0.0;
  // the server checkpoints its state and compacts mission.log this often (simulated s; 0:
  // never): the log then holds full inputs for at most this long (missionlog/mission_log.h)
  double log_checkpoint_every_s = 600.0;
  int frame_width = 1280;
  int frame_height = 720;
  bool render = true;
  // An MCAP file of every DDS topic of the run (`--record`); a relative path is under the
  // output directory. Empty: no recording.
  std::string record;
  // The Foxglove WebSocket server's [ADDR:]PORT, or "off" (`--foxglove` overrides it). Empty:
  // with --serve, next to the web UI (mission_server/foxglove_bridge.h), else none.
  std::string foxglove;
};

// --- faults ------------------------------------------------------------------------------
enum class FaultKind {
  kKill,            // the agent stops for good (battery disconnected)
  kBrownout,        // the cell sags below the regulator's dropout: MCU reset
  kWireBurnout,     // one SMA wire opens: that tail stops
  kFirmwareHang,    // the MCU stops ticking (outputs freeze)
  kTrackerDropout,  // the tracker loses the agent (or every agent)
  kDdsLoss,         // samples to / from the agent (or all) are dropped
  kDdsDelay,        // samples to / from the agent (or all) are delayed
  kServerCrash,     // the mission server process dies (and maybe restarts)
};

// Each kind's arguments, filled by the loader with the defaults and ranges of
// docs/mission_file.md; infinity means "for the rest of the run".
struct Kill {};
struct Brownout {
  double duration_s = 0;
};
struct WireBurnout {
  int tail = 1;  // 1 (right) or 2 (left)
};
struct FirmwareHang {
  double duration_s = 0;
};
struct TrackerDropout {
  double duration_s = 0;
};
struct DdsLoss {
  double duration_s = 0;
  double loss_fraction = 0;  // of the samples to and from the agent, 0 to 1
};
struct DdsDelay {
  double delay_s = 0;
  double duration_s = 0;
};
struct ServerCrash {
  double restart_after_s = 0;
};
// In FaultKind's order (KindOf relies on it).
using FaultEffect = std::variant<Kill, Brownout, WireBurnout, FirmwareHang, TrackerDropout, DdsLoss,
                                 DdsDelay, ServerCrash>;

struct Fault {
  FaultEffect effect;
  std::optional<std::size_t> agent;  // 0-based agent index; absent: every agent / not per agent
  double at_s = 0.0;
  SourceMark mark;
};

static_assert(
    std::is_same_v<
        std::variant_alternative_t<static_cast<std::size_t>(FaultKind::kKill), FaultEffect>,
        Kill> &&
    std::is_same_v<
        std::variant_alternative_t<static_cast<std::size_t>(FaultKind::kServerCrash), FaultEffect>,
        ServerCrash> &&
    std::variant_size_v<FaultEffect> == 8);

inline FaultKind KindOf(const Fault& fault) {
  return static_cast<FaultKind>(fault.effect.index());
}

// --- the mission -------------------------------------------------------------------------
struct Mission {
  std::string name;
  std::string description;
  std::filesystem::path source_file;  // the file it was loaded from ("<string>" if parsed)
  std::uint64_t seed = 1;
  ClockConfig clock;
  PondConfig pond;
  AgentsConfig agents;
  PollutionConfig pollution;
  SurveyConfig survey;
  EndConfig end;
  OutputConfig outputs;
  std::vector<Fault> faults;
};

// Names as written in mission files.
std::string_view ToString(ClockMode mode);
std::string_view ToString(PlacementRule rule);
std::string_view ToString(PollutionModel model);
std::string_view ToString(FaultKind kind);

}  // namespace swima::mission
