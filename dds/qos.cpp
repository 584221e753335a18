#include "dds/qos.h"

#include <algorithm>
#include <limits>
#include <new>
#include <string>
#include <utility>

namespace swima::dds {
namespace {

dds_duration_t ToDuration(std::chrono::milliseconds ms) {
  return DDS_MSECS(ms.count());
}

}  // namespace

Qos::Qos() : qos_(dds_create_qos()) {
  if (qos_ == nullptr) throw std::bad_alloc();
}

Qos::Qos(const Qos& other) : Qos() {
  (void)dds_copy_qos(qos_, other.qos_);
}

Qos::Qos(Qos&& other) noexcept : qos_(std::exchange(other.qos_, nullptr)) {}

Qos& Qos::operator=(Qos other) noexcept {
  std::swap(qos_, other.qos_);
  return *this;
}

Qos::~Qos() {
  if (qos_ != nullptr) dds_delete_qos(qos_);
}

QosPolicies Qos::Policies() const {
  QosPolicies p;
  dds_reliability_kind_t rel = DDS_RELIABILITY_RELIABLE;
  dds_duration_t blocking = 0;
  if (dds_qget_reliability(qos_, &rel, &blocking)) p.reliable = rel == DDS_RELIABILITY_RELIABLE;
  dds_history_kind_t hist = DDS_HISTORY_KEEP_LAST;
  int32_t depth = 1;
  if (dds_qget_history(qos_, &hist, &depth)) {
    p.keep_all = hist == DDS_HISTORY_KEEP_ALL;
    p.depth = p.keep_all ? 0 : depth;
  }
  dds_durability_kind_t dur = DDS_DURABILITY_VOLATILE;
  if (dds_qget_durability(qos_, &dur)) p.transient_local = dur == DDS_DURABILITY_TRANSIENT_LOCAL;
  dds_liveliness_kind_t live = DDS_LIVELINESS_AUTOMATIC;
  dds_duration_t lease = DDS_INFINITY;
  if (dds_qget_liveliness(qos_, &live, &lease)) {
    p.manual_by_topic_liveliness = live == DDS_LIVELINESS_MANUAL_BY_TOPIC;
    p.liveliness_lease_ns = lease == DDS_INFINITY ? -1 : lease;
  }
  return p;
}

Qos& Qos::Reliable(std::chrono::milliseconds max_blocking_time) {
  dds_qset_reliability(qos_, DDS_RELIABILITY_RELIABLE, ToDuration(max_blocking_time));
  return *this;
}

Qos& Qos::BestEffort() {
  dds_qset_reliability(qos_, DDS_RELIABILITY_BEST_EFFORT, 0);
  return *this;
}

Qos& Qos::KeepLast(int32_t depth) {
  dds_qset_history(qos_, DDS_HISTORY_KEEP_LAST, depth);
  return *this;
}

Qos& Qos::KeepAll() {
  dds_qset_history(qos_, DDS_HISTORY_KEEP_ALL, DDS_LENGTH_UNLIMITED);
  return *this;
}

Qos& Qos::Volatile() {
  dds_qset_durability(qos_, DDS_DURABILITY_VOLATILE);
  return *this;
}

Qos& Qos::TransientLocal(int32_t replay_depth) {
  dds_qset_durability(qos_, DDS_DURABILITY_TRANSIENT_LOCAL);
  // Cyclone sizes what a transient-local writer keeps for late joiners by the durability
  // service history (default keep-last 1), not by the writer's own history.
  if (replay_depth == kReplayAll) {
    dds_qset_durability_service(qos_, 0, DDS_HISTORY_KEEP_ALL, DDS_LENGTH_UNLIMITED,
                                DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  } else {
    dds_qset_durability_service(qos_, 0, DDS_HISTORY_KEEP_LAST, replay_depth, DDS_LENGTH_UNLIMITED,
                                DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  }
  return *this;
}

Qos& Qos::Xcdr1Only() {
  const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(qos_, 1, &xcdr1);
  return *this;
}

Qos& Qos::EntityName(std::string_view name) {
  dds_qset_entity_name(qos_, std::string(name).c_str());
  return *this;
}

Qos& Qos::ManualLiveliness(std::chrono::milliseconds lease) {
  dds_qset_liveliness(qos_, DDS_LIVELINESS_MANUAL_BY_TOPIC, DDS_MSECS(lease.count()));
  return *this;
}

Qos& Qos::Partition(std::string_view name) {
  dds_qset_partition1(qos_, std::string(name).c_str());
  return *this;
}

Qos& Qos::UserData(std::string_view bytes) {
  dds_qset_userdata(qos_, bytes.data(), bytes.size());
  return *this;
}

std::string Qos::UserDataText() const {
  void* data = nullptr;
  size_t size = 0;
  if (!dds_qget_userdata(qos_, &data, &size) || data == nullptr) return {};
  std::string text(static_cast<const char*>(data), size);
  dds_free(data);
  return text;
}

Qos& Qos::Property(std::string_view name, std::string_view value) {
  dds_qset_prop(qos_, std::string(name).c_str(), std::string(value).c_str());
  return *this;
}

namespace qos {

int32_t AgentTopicDepth(std::size_t agents) {
  const std::size_t depth = agents * static_cast<std::size_t>(kSamplesInFlightPerAgent);
  return depth > static_cast<std::size_t>(kMinAgentTopicDepth)
             ? static_cast<int32_t>(
                   std::min<std::size_t>(depth, std::numeric_limits<int32_t>::max()))
             : kMinAgentTopicDepth;
}

// Reliable keep-last for the 10 Hz state topics: a reliable writer serves both reliable readers
// (ROS 2's default) and best-effort ones (ROS 2 sensor profile), a best-effort writer only the
// latter. The topics are keyless, so the depth counts every agent's samples together: a
// keep-last writer drops even an unacknowledged sample once `depth` newer ones are written
// (Cyclone's dds_whc.c), and a reader's history holds `depth` samples not yet taken, so the
// depth is the agents handled times the samples in flight per agent. A slow reader loses the
// oldest samples, never the newest state; a writer never blocks (AgentTopicDepth(1) samples of
// ~100 B stay far below the 500 kB at which Cyclone throttles a writer).
Qos Telemetry(std::size_t agents) {
  // the server's liveliness check in real time: an agent that writes no telemetry for 2 s of
  // wall time (off, hung, out of radio range) is lost; agents write at 10 Hz of simulated time
  return Qos()
      .Reliable()
      .KeepLast(AgentTopicDepth(agents))
      .Volatile()
      .Xcdr1Only()
      .ManualLiveliness(std::chrono::milliseconds(2000));
}
Qos TrackerPose(std::size_t agents) {
  return Qos().Reliable().KeepLast(AgentTopicDepth(agents)).Volatile().Xcdr1Only();
}

// Each agent's newest set-point is what matters; the router takes every command and keeps the
// newest per agent (sim/command_router.cpp).
Qos HeadingCommand(std::size_t agents) {
  return Qos().Reliable().KeepLast(AgentTopicDepth(agents)).Volatile().Xcdr1Only();
}

// Every reading feeds the map: keep all until every matched reader has acknowledged it (a slow
// reader makes write() wait up to 1 s before it fails with a timeout), and replay the last
// kSampleReplayDepth of each agent to a reader that joins late (a restarted server: what it
// had not logged when it died is at most a step or two of samples, and an agent holds its
// samples on board while no reader is matched, sim/sim_host.cpp). Replaying everything kept
// every sample in the agent's writer for the whole run: ~330 B each, 6 GB per simulated hour
// at 1000 agents and 5 Hz (bench/results/soak.md).
Qos PollutionSample() {
  return Qos()
      .Reliable(std::chrono::seconds(1))
      .KeepAll()
      .TransientLocal(kSampleReplayDepth)
      .Xcdr1Only();
}

// A UI that opens mid-mission sees the last status at once.
Qos MissionStatus() {
  return Qos().Reliable().KeepLast(1).TransientLocal(1).Xcdr1Only();
}

// Frames are ~1 MB in ~17 fragments: reliable so one lost fragment is resent rather than the
// frame dropped; keep-last 1 so a slow viewer skips frames; 1 s to wait for buffer space.
Qos Frame() {
  return Qos().Reliable(std::chrono::seconds(1)).KeepLast(1).Volatile().Xcdr1Only();
}

// One clock sample per step; a short queue so a briefly busy reader still sees each step.
Qos Clock() {
  return Qos().Reliable().KeepLast(8).Volatile().Xcdr1Only();
}

// Acks are cumulative (acking step n acks all before it), but the keyless topic also carries a
// resumed server's republish requests (participant_id kRepublishRequestId): a short queue so
// an ack written right after a request does not replace it.
Qos StepAck() {
  return Qos().Reliable().KeepLast(8).Volatile().Xcdr1Only();
}

// Commands are rare and each one counts; volatile so a late pond does not replay old kills.
Qos SimControl() {
  return Qos().Reliable().KeepLast(32).Volatile().Xcdr1Only();
}

// rmw_cyclonedds' own writer of ros_discovery_info (rmw_context_impl_s::init): a ROS 2 tool
// started later gets each participant's current nodes at once.
Qos RosDiscoveryInfo() {
  return Qos().Reliable().KeepLast(1).TransientLocal(1).Xcdr1Only();
}

}  // namespace qos
}  // namespace swima::dds
