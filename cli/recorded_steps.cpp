#include "recorded_steps.h"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>

#include "dds/swima_dds.h"
#include "recorder/ros2_schema.h"

namespace swima::cli {
namespace {

enum class Kind { kOther, kClock, kPose, kTelemetry, kSample };

template <dds::TopicType T>
bool Is(const mcap::Channel& c) {
  return c.topic == recorder::RosTopicName(dds::TopicTraits<T>::kTopicName);
}

Kind KindOf(const mcap::Channel& c) {
  if (Is<dds::Clock>(c)) return Kind::kClock;
  if (Is<dds::TrackerPose>(c)) return Kind::kPose;
  if (Is<dds::AgentTelemetry>(c)) return Kind::kTelemetry;
  if (Is<dds::PollutionSample>(c)) return Kind::kSample;
  return Kind::kOther;
}

template <dds::TopicType T>
T Decode(const mcap::Message& m) {
  try {
    return dds::FromCdr<T>(m.data);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("offset " + std::to_string(m.file_offset) + ": message " +
                                std::to_string(m.sequence) + ": " + e.what());
  }
}

std::map<uint16_t, Kind> KindsOf(const mcap::Reader& reader) {
  std::map<uint16_t, Kind> kinds;
  for (const auto& [id, channel] : reader.channels()) kinds[id] = KindOf(channel);
  return kinds;
}

// `order`: by log time, then file order
RecordedSteps StepsIn(const std::vector<const mcap::Message*>& order,
                      std::map<uint16_t, Kind>& kinds) {
  RecordedSteps out;
  missionlog::LoggedStep before_first_clock;  // inputs stamped before any step: the first's
  for (const mcap::Message* m : order) {
    missionlog::LoggedStep& step = out.steps.empty() ? before_first_clock : out.steps.back();
    switch (kinds[m->channel_id]) {
      case Kind::kClock: {
        const dds::Clock c = Decode<dds::Clock>(*m);
        if (c.paused) {
          out.end_time_s = c.time_s;
          out.ended = true;
          break;
        }
        missionlog::LoggedStep next;
        next.step = c.step;
        next.time_s = c.time_s;
        if (out.steps.empty()) {
          next.poses = std::move(before_first_clock.poses);
          next.telemetry = std::move(before_first_clock.telemetry);
          next.samples = std::move(before_first_clock.samples);
        }
        out.steps.push_back(std::move(next));
        break;
      }
      case Kind::kPose:
        step.poses.push_back(Decode<dds::TrackerPose>(*m));
        break;
      case Kind::kTelemetry:
        step.telemetry.push_back(Decode<dds::AgentTelemetry>(*m));
        break;
      case Kind::kSample:
        step.samples.push_back(Decode<dds::PollutionSample>(*m));
        break;
      case Kind::kOther:
        break;
    }
  }
  if (!out.ended && !out.steps.empty()) out.end_time_s = out.steps.back().time_s;
  return out;
}

}  // namespace

RecordedSteps StepsOf(const mcap::Reader& reader) {
  std::map<uint16_t, Kind> kinds = KindsOf(reader);
  std::vector<const mcap::Message*> order;
  for (const mcap::Message& m : reader.messages())
    if (kinds[m.channel_id] != Kind::kOther) order.push_back(&m);
  std::stable_sort(order.begin(), order.end(), [](const mcap::Message* a, const mcap::Message* b) {
    return a->log_time < b->log_time;
  });
  return StepsIn(order, kinds);
}

RecordedSteps StepsBetween(const mcap::Reader& reader, mcap::Timestamp from, mcap::Timestamp to) {
  std::map<uint16_t, Kind> kinds = KindsOf(reader);
  std::vector<const mcap::Message*> order = reader.MessagesInRange(from, to);
  std::erase_if(order,
                [&](const mcap::Message* m) { return kinds[m->channel_id] == Kind::kOther; });
  return StepsIn(order, kinds);
}

}  // namespace swima::cli
