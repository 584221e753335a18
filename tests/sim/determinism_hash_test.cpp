// The stored determinism hash (as Box2D's tests keep one): the default mission's pond and
// agents, coupled by sim/agent_coupling.h with no DDS, stepped kPhysicsSteps physics steps on a
// fixed command schedule; a hash of every agent's state and every body's pose, bit for bit,
// must equal kExpectedHash. A changed hash needs a reason in its commit (tests/README.md).
// Regenerate: SWIMA_PRINT_DETERMINISM_HASH=1 build/bin/sim_tests --gtest_filter='*Hash*'
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "geom/angle.h"
#include "mission/load_mission.h"
#include "mission/placement.h"
#include "sim/agent_coupling.h"
#include "sim/mission_setup.h"

namespace swima::sim {
namespace {

constexpr uint64_t kExpectedHash = 0xaeae7f02d853b13cULL;
constexpr int kPhysicsSteps = 3000;             // 30 s: boot, then two heading changes
constexpr int kCommandEveryPhysicsSteps = 100;  // a command each second, as the server sends

// FNV-1a over the bytes of each value (doubles bit-exactly).
class Hash {
 public:
  template <typename T>
  void Add(const T& v) {
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, &v, sizeof(T));
    for (unsigned char b : bytes) h_ = (h_ ^ b) * 0x100000001b3ULL;
  }
  uint64_t value() const { return h_; }

 private:
  uint64_t h_ = 0xcbf29ce484222325ULL;
};

void AddAgent(Hash& h, const AgentState& a) {
  h.Add(static_cast<int>(a.fw.mode));
  h.Add(a.fw.tick);
  h.Add(a.fw.gyro_bias_rad_s);
  h.Add(a.fw.rate_hat_rad_s);
  h.Add(a.fw.psi_hat_rad);
  h.Add(a.fw.psi_d_rad);
  const firmware::FirmwareTelemetry fw = firmware::FirmwareReport(a.fw);
  h.Add(fw.u1);
  h.Add(fw.u2);
  h.Add(a.cell.soc);
  h.Add(a.cell.v_rc_v);
  h.Add(a.cell.energy_out_j);
  h.Add(a.power.mcu_powered);
  h.Add(a.power.brownouts);
  h.Add(a.power.last_terminal_v);
  h.Add(a.power.last_current_a);
  for (const models::SmaState& s : a.sma) {
    h.Add(s.temperature_c);
    h.Add(s.austenite);
    h.Add(s.stroke_rad);
    h.Add(s.stroke_rate_rad_s);
  }
}

void AddBody(Hash& h, const world::BodyState& b) {
  h.Add(b.x_m);
  h.Add(b.y_m);
  h.Add(b.psi_rad);
  h.Add(b.vx_m_s);
  h.Add(b.vy_m_s);
  h.Add(b.yaw_rate_rad_s);
}

// The heading agent i is told at command k: its own, turning by a fixed step each time.
double Heading(size_t i, int k) {
  return geom::WrapAngle(0.7 * static_cast<double>(i) + 0.4 * static_cast<double>(k / 10));
}

uint64_t RunPond() {
  const mission::Mission m = mission::LoadMission(SWIMA_MISSIONS_DIR "/pond_survey.yaml");
  const AgentDef def = AgentDefFromMission(m);
  world::Pond pond(PondDefFromMission(m));
  const auto poses = mission::StartPoses(m);
  const uint64_t ticks = coupling::TicksPerPhysicsStep(def);
  std::vector<AgentState> agents;
  std::vector<world::BodyId> bodies;
  std::vector<coupling::CouplingState> couplings(poses.size());
  std::vector<firmware::CommandMailbox> pending(poses.size());
  for (size_t i = 0; i < poses.size(); ++i) {
    agents.push_back(MakeAgentState(def, m.seed, AgentId{static_cast<uint32_t>(i)}));
    bodies.push_back(
        pond.AddSwimmer(poses[i].position_m.x, poses[i].position_m.y, poses[i].heading_rad));
  }
  for (int step = 0; step < kPhysicsSteps; ++step) {
    if (step % kCommandEveryPhysicsSteps == 0) {
      const int k = step / kCommandEveryPhysicsSteps;
      for (size_t i = 0; i < agents.size(); ++i) {
        pending[i].fresh = true;
        pending[i].seq = static_cast<uint32_t>(k + 1);
        pending[i].heading_rad = Heading(i, k);
        pending[i].enable = true;
      }
    }
    for (size_t i = 0; i < agents.size(); ++i)
      coupling::TickThroughPhysicsStep(def, ticks, agents[i], couplings[i], pending[i], pond,
                                       bodies[i]);
    pond.Step(world::kPhysicsStepS);
  }
  Hash h;
  for (size_t i = 0; i < agents.size(); ++i) {
    AddAgent(h, agents[i]);
    AddBody(h, pond.State(bodies[i]));
  }
  return h.value();
}

TEST(DeterminismHash, DefaultPondAfterThirtySeconds) {
  const uint64_t hash = RunPond();
  if (std::getenv("SWIMA_PRINT_DETERMINISM_HASH"))
    std::printf("determinism hash: 0x%016llxULL\n", static_cast<unsigned long long>(hash));
  EXPECT_EQ(hash, kExpectedHash) << "the pond's state changed; if on purpose, put the new hash "
                                    "in kExpectedHash and the reason in the commit";
}

TEST(DeterminismHash, SameRunSameHash) {
  EXPECT_EQ(RunPond(), RunPond());
}

}  // namespace
}  // namespace swima::sim
