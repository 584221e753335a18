// fastdds_subscriber: an outside subscriber on eProsima Fast DDS 2.9, built only from
// idl/swarm_agent.idl (fastddsgen) and the Fast DDS API. Counts the distinct agents on
// rt/swarm/agent_telemetry published by Cyclone DDS on this machine's loopback.
//
//   fastdds_subscriber --expect N --timeout S [--domain D] [--peers P] [--depth K]
//
// Output, decode check and exit code as c_subscriber, with "vendor":"fastdds".
//
// What it takes for Fast DDS to read Cyclone on loopback here (see idl/TOPICS.md):
//  - UDPv4 only (no shared memory: Cyclone does not speak it), bound to 127.0.0.1;
//  - Cyclone's unicast discovery ports as initial peers: lo has no multicast, so SPDP must be
//    sent to 127.0.0.1:7400+250*D+10+2*i for participant indices i = 0..P-1;
//  - a reader history deep enough for every agent's samples: the topic is keyless (as ROS 2's
//    are), one instance holds them all (--depth, default 1024);
//  - the type name exactly "swarm_msgs::msg::dds_::AgentTelemetry_" and XCDR1 data.
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <memory>
#include <string>
#include <unordered_set>

#include "swarm_agentPubSubTypes.h"

namespace {

// --verify sim: a real simulation's telemetry, checked for physical plausibility instead.
bool g_verify_sim = false;

using namespace eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::IPLocator;
using eprosima::fastrtps::rtps::Locator_t;

constexpr const char* kTopicName = "rt/swarm/agent_telemetry";
constexpr const char* kTypeName = "swarm_msgs::msg::dds_::AgentTelemetry_";

struct Args {
  long expect = -1;
  double timeout_s = -1.0;
  long domain = 0;
  long peers = 32;  // Cyclone participant indices to reach (one per Cyclone process)
  long depth = 1024;
};

[[noreturn]] void Usage() {
  std::fprintf(stderr,
               "usage: fastdds_subscriber --expect N --timeout S [--domain D] [--peers P] "
               "[--depth K]\n");
  std::exit(2);
}

Args Parse(int argc, char** argv) {
  Args args;
  for (int i = 1; i < argc; i += 2) {
    if (i + 1 >= argc) Usage();
    const std::string key = argv[i];
    const char* value = argv[i + 1];
    if (key == "--verify") {
      g_verify_sim = std::string(value) == "sim";
    } else if (key == "--expect") {
      args.expect = std::strtol(value, nullptr, 10);
    } else if (key == "--timeout") {
      args.timeout_s = std::strtod(value, nullptr);
    } else if (key == "--domain") {
      args.domain = std::strtol(value, nullptr, 10);
    } else if (key == "--peers") {
      args.peers = std::strtol(value, nullptr, 10);
    } else if (key == "--depth") {
      args.depth = std::strtol(value, nullptr, 10);
    } else {
      Usage();
    }
  }
  if (args.expect < 0 || args.timeout_s <= 0.0 || args.domain < 0 || args.domain > 232 ||
      args.peers < 1 || args.peers > 120 || args.depth < 1 || args.depth > 1000000) {
    Usage();
  }
  return args;
}

[[noreturn]] void Fail(const char* what) {
  std::fprintf(stderr, "fastdds_subscriber: %s\n", what);
  std::exit(2);
}

DomainParticipantQos MakeParticipantQos(const Args& args) {
  DomainParticipantQos qos = PARTICIPANT_QOS_DEFAULT;
  qos.name("fastdds_subscriber");
  // UDPv4 on loopback only: no shared-memory transport.
  qos.transport().use_builtin_transports = false;
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.push_back("127.0.0.1");
  udp->receiveBufferSize = 4 * 1024 * 1024;
  qos.transport().user_transports.push_back(udp);
  // Cyclone's unicast discovery ports (DDSI port mapping: PB 7400, DG 250, PG 2, d1 10).
  for (long index = 0; index < args.peers; ++index) {
    Locator_t peer;
    IPLocator::setIPv4(peer, 127, 0, 0, 1);
    peer.port = static_cast<uint32_t>(7400 + 250 * args.domain + 10 + 2 * index);
    qos.wire_protocol().builtin.initialPeersList.push_back(peer);
  }
  return qos;
}

DataReaderQos MakeReaderQos(const Args& args) {
  DataReaderQos qos = DATAREADER_QOS_DEFAULT;
  qos.reliability().kind = RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = VOLATILE_DURABILITY_QOS;
  qos.history().kind = KEEP_LAST_HISTORY_QOS;
  // keyless topic: one instance, every agent's samples in one history (the default limits,
  // 400 samples per instance, would be inconsistent with a deeper history)
  qos.history().depth = static_cast<int32_t>(args.depth);
  qos.resource_limits().max_instances = 1;
  qos.resource_limits().max_samples_per_instance = static_cast<int32_t>(args.depth);
  qos.resource_limits().max_samples = static_cast<int32_t>(args.depth);
  qos.type_consistency().representation.m_value.clear();
  qos.type_consistency().representation.m_value.push_back(XCDR_DATA_REPRESENTATION);
  qos.data_sharing().off();
  return qos;
}

// What telemetry_publisher writes (see c_subscriber.c).
bool DecodedAsSent(const swarm_msgs::msg::dds_::AgentTelemetry_& s) {
  const uint32_t id = s.agent_id();
  if (g_verify_sim)
    return s.battery_v() >= 2.5 && s.battery_v() <= 4.3 && s.soc() >= 0.0 && s.soc() <= 1.0 &&
           s.firmware_state() <= 4 && s.u1() >= 0.0 && s.u1() <= 0.5 && s.u2() >= 0.0 &&
           s.u2() <= 0.5;
  return s.u1() == 0.5 && s.u2() == -0.25 && s.battery_v() == 3.7 && s.soc() == 1.0 &&
         s.firmware_state() == id % 5 && s.brownouts() == id && s.commands_rejected() == 2 * id + 1;
}

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

void PrintTime(const char* key, double t, bool known) {
  if (known) {
    std::printf("\"%s\":%.3f", key, t);
  } else {
    std::printf("\"%s\":null", key);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const Args args = Parse(argc, argv);
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  const auto start = std::chrono::steady_clock::now();

  DomainParticipantFactory* factory = DomainParticipantFactory::get_instance();
  DomainParticipant* participant =
      factory->create_participant(static_cast<DomainId_t>(args.domain), MakeParticipantQos(args));
  if (participant == nullptr) Fail("create_participant failed");

  TypeSupport type(new swarm_msgs::msg::dds_::AgentTelemetry_PubSubType());
  if (type.get_type_name() != kTypeName) Fail("fastddsgen registered an unexpected type name");
  if (type.register_type(participant) != ReturnCode_t::RETCODE_OK) Fail("register_type failed");
  Topic* topic = participant->create_topic(kTopicName, type.get_type_name(), TOPIC_QOS_DEFAULT);
  if (topic == nullptr) Fail("create_topic failed");
  Subscriber* subscriber = participant->create_subscriber(SUBSCRIBER_QOS_DEFAULT);
  if (subscriber == nullptr) Fail("create_subscriber failed");
  DataReader* reader = subscriber->create_datareader(topic, MakeReaderQos(args));
  if (reader == nullptr) Fail("create_datareader failed");

  std::unordered_set<uint32_t> seen;
  bool any = false;
  double first_sample_s = 0.0;
  double all_seen_s = 0.0;
  bool all_seen = args.expect == 0;
  unsigned long decode_errors = 0;
  swarm_msgs::msg::dds_::AgentTelemetry_ sample;
  SampleInfo info;
  while (!all_seen) {
    const double left_s = args.timeout_s - Seconds(start);
    if (left_s <= 0.0) break;
    const double wait_s = left_s < 0.1 ? left_s : 0.1;
    reader->wait_for_unread_message(eprosima::fastrtps::Duration_t(wait_s));
    while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      if (!DecodedAsSent(sample)) ++decode_errors;
      const double t = Seconds(start);
      if (!any) {
        any = true;
        first_sample_s = t;
      }
      if (seen.insert(sample.agent_id()).second) {
        std::printf("agent_id %u first seen at %.3f s (%zu/%ld)\n", sample.agent_id(), t,
                    seen.size(), args.expect);
        if (static_cast<long>(seen.size()) >= args.expect && !all_seen) {
          all_seen = true;
          all_seen_s = t;
        }
      }
    }
  }

  std::printf("{\"vendor\":\"fastdds\",\"agents_seen\":%zu,", seen.size());
  PrintTime("first_sample_s", first_sample_s, any);
  std::printf(",");
  PrintTime("all_seen_s", all_seen_s, all_seen);
  std::printf(",\"decode_errors\":%lu}\n", decode_errors);
  std::fflush(stdout);

  participant->delete_contained_entities();
  factory->delete_participant(participant);
  return all_seen && decode_errors == 0 ? 0 : 1;
}
