// The swarm's message types and, for each, its topic name, descriptor and QoS profile.
// Writer<AgentTelemetry> and Reader<AgentTelemetry> find everything they need here.
#pragma once

#include <dds/dds.h>

#include <concepts>
#include <cstdint>
#include <tuple>

#include "dds/qos.h"
#include "idl/rmw_dds_common.h"
#include "idl/swarm_agent.h"
#include "idl/swarm_mission.h"
#include "idl/swarm_sim.h"
#include "util/agent_health.h"

namespace swima::dds {

// The generated C types (idl/*.idl), by their short names.
using AgentTelemetry = swarm_msgs_msg_dds__AgentTelemetry_;
using TrackerPose = swarm_msgs_msg_dds__TrackerPose_;
using HeadingCommand = swarm_msgs_msg_dds__HeadingCommand_;
using PollutionSample = swarm_msgs_msg_dds__PollutionSample_;
using MissionStatus = swarm_msgs_msg_dds__MissionStatus_;
using Frame = swarm_msgs_msg_dds__Frame_;
using Clock = swarm_msgs_msg_dds__Clock_;
using StepAck = swarm_msgs_msg_dds__StepAck_;
using SimControl = swarm_msgs_msg_dds__SimControl_;
// ROS 2's ros_discovery_info (idl/rmw_dds_common.idl; dds/ros_graph.h publishes it).
using ParticipantEntitiesInfo = rmw_dds_common_msg_dds__ParticipantEntitiesInfo_;

// AgentTelemetry::firmware_state carries an AgentHealth (util/agent_health.h) as its uint8.
static_assert(sizeof(AgentTelemetry::firmware_state) == sizeof(AgentHealth));
static_assert(static_cast<uint8_t>(AgentHealth::kRunning) ==
              swarm_msgs_msg_AgentTelemetry_Constants_FIRMWARE_RUNNING);
static_assert(static_cast<uint8_t>(AgentHealth::kBrownedOut) ==
              swarm_msgs_msg_AgentTelemetry_Constants_FIRMWARE_BROWNED_OUT);
static_assert(static_cast<uint8_t>(AgentHealth::kBooting) ==
              swarm_msgs_msg_AgentTelemetry_Constants_FIRMWARE_BOOTING);
static_assert(static_cast<uint8_t>(AgentHealth::kFailsafe) ==
              swarm_msgs_msg_AgentTelemetry_Constants_FIRMWARE_FAILSAFE);
static_assert(static_cast<uint8_t>(AgentHealth::kOff) ==
              swarm_msgs_msg_AgentTelemetry_Constants_FIRMWARE_OFF);

constexpr uint8_t ToWireFirmwareState(AgentHealth h) {
  return static_cast<uint8_t>(h);
}
// A value past the last one (a foreign or broken writer) reads as kOff.
constexpr AgentHealth FromWireFirmwareState(uint8_t v) {
  return v <= static_cast<uint8_t>(kLastAgentHealth) ? static_cast<AgentHealth>(v)
                                                     : AgentHealth::kOff;
}

// Specialised below for every type in idl/; see idl/TOPICS.md for each topic's contract.
//   kTopicName    the DDS topic name ("rt/" + the ROS 2 topic name)
//   Descriptor()  the idlc-generated type descriptor
//   DefaultQos()  the topic's QoS profile from dds/qos.h
template <typename T>
struct TopicTraits;

template <typename T>
concept TopicType = requires {
  { TopicTraits<T>::kTopicName } -> std::convertible_to<const char*>;
  { TopicTraits<T>::Descriptor() } -> std::same_as<const dds_topic_descriptor_t*>;
  { TopicTraits<T>::DefaultQos() } -> std::same_as<Qos>;
};

template <>
struct TopicTraits<AgentTelemetry> {
  static constexpr const char* kTopicName = "rt/swarm/agent_telemetry";
  static const dds_topic_descriptor_t* Descriptor() {
    return &swarm_msgs_msg_dds__AgentTelemetry__desc;
  }
  static Qos DefaultQos() { return qos::Telemetry(); }
};

template <>
struct TopicTraits<TrackerPose> {
  static constexpr const char* kTopicName = "rt/swarm/tracker_pose";
  static const dds_topic_descriptor_t* Descriptor() {
    return &swarm_msgs_msg_dds__TrackerPose__desc;
  }
  static Qos DefaultQos() { return qos::TrackerPose(); }
};

template <>
struct TopicTraits<HeadingCommand> {
  static constexpr const char* kTopicName = "rt/swarm/heading_command";
  static const dds_topic_descriptor_t* Descriptor() {
    return &swarm_msgs_msg_dds__HeadingCommand__desc;
  }
  static Qos DefaultQos() { return qos::HeadingCommand(); }
};

template <>
struct TopicTraits<PollutionSample> {
  static constexpr const char* kTopicName = "rt/swarm/pollution_sample";
  static const dds_topic_descriptor_t* Descriptor() {
    return &swarm_msgs_msg_dds__PollutionSample__desc;
  }
  static Qos DefaultQos() { return qos::PollutionSample(); }
};

template <>
struct TopicTraits<MissionStatus> {
  static constexpr const char* kTopicName = "rt/swarm/mission_status";
  static const dds_topic_descriptor_t* Descriptor() {
    return &swarm_msgs_msg_dds__MissionStatus__desc;
  }
  static Qos DefaultQos() { return qos::MissionStatus(); }
};

template <>
struct TopicTraits<Frame> {
  static constexpr const char* kTopicName = "rt/swarm/frame";
  static const dds_topic_descriptor_t* Descriptor() { return &swarm_msgs_msg_dds__Frame__desc; }
  static Qos DefaultQos() { return qos::Frame(); }
};

template <>
struct TopicTraits<Clock> {
  static constexpr const char* kTopicName = "rt/swarm/clock";
  static const dds_topic_descriptor_t* Descriptor() { return &swarm_msgs_msg_dds__Clock__desc; }
  static Qos DefaultQos() { return qos::Clock(); }
};

template <>
struct TopicTraits<StepAck> {
  static constexpr const char* kTopicName = "rt/swarm/step_ack";
  static const dds_topic_descriptor_t* Descriptor() { return &swarm_msgs_msg_dds__StepAck__desc; }
  static Qos DefaultQos() { return qos::StepAck(); }
};

template <>
struct TopicTraits<SimControl> {
  static constexpr const char* kTopicName = "rt/swarm/sim_control";
  static const dds_topic_descriptor_t* Descriptor() {
    return &swarm_msgs_msg_dds__SimControl__desc;
  }
  static Qos DefaultQos() { return qos::SimControl(); }
};

// Not a swarm topic (not in AllTopicTypes): ROS 2's graph, named without "rt/" as rmw does.
template <>
struct TopicTraits<ParticipantEntitiesInfo> {
  static constexpr const char* kTopicName = "ros_discovery_info";
  static const dds_topic_descriptor_t* Descriptor() {
    return &rmw_dds_common_msg_dds__ParticipantEntitiesInfo__desc;
  }
  static Qos DefaultQos() { return qos::RosDiscoveryInfo(); }
};

// The DDS type name of T, e.g. "swarm_msgs::msg::dds_::AgentTelemetry_" (from the descriptor).
template <TopicType T>
const char* TypeName() {
  return TopicTraits<T>::Descriptor()->m_typename;
}

// Every topic type, for code that handles all of them (tests, `swarm topics`).
using AllTopicTypes = std::tuple<AgentTelemetry, TrackerPose, HeadingCommand, PollutionSample,
                                 MissionStatus, Frame, Clock, StepAck, SimControl>;

}  // namespace swima::dds
