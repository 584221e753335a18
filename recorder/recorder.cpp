#include "recorder/recorder.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "recorder/offered_qos.h"
#include "recorder/ros2_schema.h"

namespace swima::recorder {
namespace {

mcap::WriterOptions McapOptions() {
  mcap::WriterOptions o;
  o.profile = "ros2";
  o.library = "swima-swarm recorder (swima_mcap)";
  o.compression = mcap::Compression::kZstd;
  return o;
}

mcap::Timestamp SimTimeNs(double sim_time_s) {
  return sim_time_s > 0 ? static_cast<mcap::Timestamp>(std::llround(sim_time_s * 1e9)) : 0;
}

}  // namespace

template <dds::TopicType T>
void Recorder::Add(Side side, bool one_writer_per_agent) {
  const dds::Qos offered = dds::TopicTraits<T>::DefaultQos();
  const std::string type = RosTypeName(dds::TypeName<T>());
  const std::string ros_topic = RosTopicName(dds::TopicTraits<T>::kTopicName);
  descriptions_.push_back({ros_topic, type, Ros2MsgSchema(type)});
  uint16_t channel = 0;
  if (writer_) {
    const uint16_t schema =
        writer_->AddSchema(type, "ros2msg", descriptions_.back().schema_ros2msg);
    channel =
        writer_->AddChannel(schema, ros_topic, "cdr",
                            {{"offered_qos_profiles", OfferedQosProfilesYaml(offered.Policies())}});
  }
  // keep-all: nothing is replaced in this reader's history before Record() takes it
  dds::Qos reader_qos = offered;
  reader_qos.KeepAll();
  if (secure_ && one_writer_per_agent) reader_qos.Partition(dds::kAllAgentsPartition);
  topics_.push_back({dds::RawReader::For<T>(participant_, reader_qos), channel, side,
                     one_writer_per_agent, ros_topic});
}

Recorder::Recorder(uint32_t domain_id, const RecorderOptions& options)
    : path_(options.path),
      participant_(domain_id, "swima-recorder", options.security),
      secure_(options.security.has_value()),
      writer_(options.path.empty() ? nullptr
                                   : std::make_unique<mcap::Writer>(options.path, McapOptions())) {
  if (writer_)
    for (const auto& [name, entries] : options.metadata) writer_->AddMetadata(name, entries);
  Add<dds::Clock>(Side::kPond, false);
  Add<dds::TrackerPose>(Side::kPond, false);
  Add<dds::AgentTelemetry>(Side::kPond, true);
  Add<dds::PollutionSample>(Side::kPond, true);
  Add<dds::HeadingCommand>(Side::kServer, false);
  Add<dds::StepAck>(Side::kServer, false);
  Add<dds::MissionStatus>(Side::kServer, false);
  Add<dds::SimControl>(Side::kServer, false);
  if (options.frames) Add<dds::Frame>(Side::kServer, false);
}

void Recorder::TakeAll(std::size_t topic_index, mcap::Timestamp t) {
  constexpr std::size_t kBatch = 256;
  Topic& topic = topics_[topic_index];
  std::size_t removed = kBatch;
  while (removed == kBatch) {
    taken_.clear();
    removed = topic.reader.Take(taken_, kBatch);
    for (const dds::RawSample& s : taken_) {
      if (writer_) writer_->Write(topic.channel_id, topic.sequence, t, t, s.cdr);
      ++topic.sequence;
      for (SampleSink* sink : sinks_) sink->OnSample(topic_index, t, s.cdr);
    }
  }
}

void Recorder::Record(Side side, double sim_time_s, std::initializer_list<AtLeast> at_least) {
  if (closed_) return;
  const mcap::Timestamp t = SimTimeNs(sim_time_s);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(kCatchUpS);
  for (SampleSink* sink : sinks_) sink->OnTime(t);
  for (std::size_t i = 0; i < topics_.size(); ++i) {
    Topic& topic = topics_[i];
    if (topic.side != side) continue;
    TakeAll(i, t);
    for (const AtLeast& want : at_least) {
      if (std::strcmp(want.dds_topic, topic.reader.topic_name()) != 0) continue;
      while (!catch_up_failed_ && topic.sequence < want.count) {
        if (std::chrono::steady_clock::now() > deadline) {
          std::fprintf(stderr,
                       "swarm recorder: %s: %u of %llu samples after %.0f s; stamping "
                       "late samples with the step they arrive in from now on\n",
                       topic.ros_topic.c_str(), topic.sequence,
                       static_cast<unsigned long long>(want.count), kCatchUpS);
          catch_up_failed_ = true;
        }
        topic.reader.WaitForData(std::chrono::milliseconds(5));
        TakeAll(i, t);
      }
    }
  }
}

bool Recorder::Matched(uint32_t agents) const {
  for (const Topic& topic : topics_) {
    if (topic.side != Side::kPond) continue;
    if (topic.reader.MatchedPublications() < (topic.one_writer_per_agent ? agents : 1u))
      return false;
  }
  return true;
}

void Recorder::Close(double sim_time_s) {
  if (closed_) return;
  Record(Side::kPond, sim_time_s);
  Record(Side::kServer, sim_time_s);
  closed_ = true;
  if (writer_) writer_->Close();
}

std::map<std::string, uint64_t> Recorder::Counts() const {
  std::map<std::string, uint64_t> counts;
  for (const Topic& topic : topics_) counts[topic.ros_topic] = topic.sequence;
  return counts;
}

}  // namespace swima::recorder
