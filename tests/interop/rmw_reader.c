/* rmw_reader: what a ROS 2 node on rmw_cyclonedds sees of a swarm run, in plain C on Cyclone
 * (no project code). It reads as rmw_cyclonedds reads (rmw_node.cpp, serdata.cpp):
 *   - the per-agent topics rt/swarm/agent_telemetry, tracker_pose, heading_command and
 *     pollution_sample through KEYLESS types (idlc -t of swarm_agent.idl with any @key
 *     removed: no keys, no XTypes type information, like rmw's sertype), XCDR1 only, reliable
 *     keep-last 1000 (rmw's default profile, deeper: one instance holds every agent);
 *     rt/swarm/clock the same way;
 *   - ros_discovery_info (rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_), keyless,
 *     reliable, transient-local, keep-all, as rmw's own subscription;
 *   - the built-in topics DCPSParticipant, DCPSPublication and DCPSSubscription.
 *
 *   rmw_reader --domain D --agents N --nodes K --timeout S
 *
 * Runs until K node messages came, a clock sample was read and every agent 0..N-1 was heard on
 * every per-agent topic (then 3 s more: discovery settles, and each agent's samples keep coming,
 * none lost), or S seconds pass; then prints one JSON object a line:
 *   {"kind":"self","guid":G}
 *   {"kind":"participant","guid":G,"name":"swima-pond","user_data":"enclave=/;"}
 *   {"kind":"writer"|"reader","guid":G,"participant":G,"topic":T,"type":Y,"user_data":U}
 *   {"kind":"node","participant":G,"namespace":"/","name":N,"readers":[G...],"writers":[G...]}
 *   {"kind":"agent_topic","topic":T,"agents_seen":K,"samples":S,"bad_samples":B,
 *    "skipped_seq":L,"backwards_seq":R,"matched":M}  (L: seq numbers an agent jumped over)
 *   {"kind":"keyless","topic":"rt/swarm/clock","samples":S,"matched":M}
 * GUIDs as 32 hex digits. Exits 0 when it got through, 1 on a timeout, 2 on a usage error. The
 * assertions are tests/interop/rmw_wire_check.py's. */
#include <inttypes.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "dds/dds.h"
#include "rmw_dds_common.h"
#include "swarm_agent.h"
#include "swarm_sim.h"

#define BATCH 64

static void check(dds_return_t rc, const char* call) {
  if (rc < 0) {
    fprintf(stderr, "rmw_reader: %s failed: %s\n", call, dds_strretcode(rc));
    exit(2);
  }
}

static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static void print_hex16(const uint8_t* v) {
  printf("\"");
  for (int i = 0; i < 16; i++) printf("%02x", v[i]);
  printf("\"");
}

static void print_guid(const char* key, const uint8_t* v) {
  printf("\"%s\":", key);
  print_hex16(v);
}

/* A JSON string of `n` bytes (USER_DATA is bytes; rmw's are printable). */
static void print_bytes(const char* key, const void* data, size_t n) {
  const unsigned char* p = data;
  printf("\"%s\":\"", key);
  for (size_t i = 0; i < n; i++) {
    if (p[i] == '"' || p[i] == '\\')
      printf("\\%c", p[i]);
    else if (p[i] < 0x20 || p[i] >= 0x7f)
      printf("\\u%04x", p[i]);
    else
      putchar(p[i]);
  }
  printf("\"");
}

/* ,"key":"text" */
static void print_text(const char* key, const char* text) {
  printf(",");
  print_bytes(key, text, strlen(text));
}

static void print_user_data(const dds_qos_t* qos) {
  void* ud = NULL;
  size_t size = 0;
  if (qos != NULL && dds_qget_userdata(qos, &ud, &size) && ud != NULL) {
    print_bytes("user_data", ud, size);
    dds_free(ud);
  } else {
    printf("\"user_data\":null");
  }
}

static dds_qos_t* xcdr1_qos(void) {
  dds_qos_t* qos = dds_create_qos();
  const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(qos, 1, &xcdr1);
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_INFINITY);
  return qos;
}

static dds_entity_t make_reader(dds_entity_t pp, const dds_topic_descriptor_t* desc,
                                const char* name, dds_qos_t* qos) {
  const dds_entity_t topic = dds_create_topic(pp, desc, name, NULL, NULL);
  check(topic, "dds_create_topic");
  const dds_entity_t reader = dds_create_reader(pp, topic, qos, NULL);
  check(reader, "dds_create_reader");
  dds_delete_qos(qos);
  return reader;
}

/* ,"key":["<gid>",...] */
static void print_gids(const char* key, const dds_sequence_rmw_dds_common_msg_dds__Gid_* seq) {
  printf(",\"%s\":[", key);
  for (uint32_t k = 0; k < seq->_length; k++) {
    printf(k ? "," : "");
    print_hex16(seq->_buffer[k].data);
  }
  printf("]");
}

static void print_node_msg(const rmw_dds_common_msg_dds__ParticipantEntitiesInfo_* m) {
  for (uint32_t i = 0; i < m->node_entities_info_seq._length; i++) {
    const rmw_dds_common_msg_dds__NodeEntitiesInfo_* n = &m->node_entities_info_seq._buffer[i];
    printf("{\"kind\":\"node\",");
    print_guid("participant", m->gid.data);
    print_text("namespace", n->node_namespace);
    print_text("name", n->node_name);
    print_gids("readers", &n->reader_gid_seq);
    print_gids("writers", &n->writer_gid_seq);
    printf("}\n");
  }
}

/* Every alive sample of a built-in topic reader. */
static void print_builtin(dds_entity_t reader, bool participants, const char* kind) {
  void* samples[BATCH] = {NULL};
  dds_sample_info_t infos[BATCH];
  int32_t n;
  const uint32_t mask = DDS_ANY_SAMPLE_STATE | DDS_ANY_VIEW_STATE | DDS_ALIVE_INSTANCE_STATE;
  while ((n = dds_take_mask(reader, samples, infos, BATCH, BATCH, mask)) > 0) {
    for (int32_t i = 0; i < n; i++) {
      if (!infos[i].valid_data) continue;
      if (participants) {
        const dds_builtintopic_participant_t* p = samples[i];
        char* name = NULL;
        printf("{\"kind\":\"participant\",");
        print_guid("guid", p->key.v);
        if (p->qos && dds_qget_entity_name(p->qos, &name) && name) {
          print_text("name", name);
          dds_free(name);
        }
        printf(",");
        print_user_data(p->qos);
        printf("}\n");
      } else {
        const dds_builtintopic_endpoint_t* e = samples[i];
        printf("{\"kind\":\"%s\",", kind);
        print_guid("guid", e->key.v);
        printf(",");
        print_guid("participant", e->participant_key.v);
        print_text("topic", e->topic_name);
        print_text("type", e->type_name);
        printf(",");
        print_user_data(e->qos);
        printf("}\n");
      }
    }
    check(dds_return_loan(reader, samples, n), "dds_return_loan");
  }
  check(n, "dds_take_mask");
}

static uint32_t matched(dds_entity_t reader) {
  dds_subscription_matched_status_t status;
  check(dds_get_subscription_matched_status(reader, &status),
        "dds_get_subscription_matched_status");
  return status.current_count;
}

/* Takes everything `reader` holds; returns the number of samples with data. */
static unsigned long take_count(dds_entity_t reader) {
  void* samples[BATCH] = {NULL};
  dds_sample_info_t infos[BATCH];
  unsigned long count = 0;
  int32_t n;
  while ((n = dds_take(reader, samples, infos, BATCH, BATCH)) > 0) {
    for (int32_t i = 0; i < n; i++) count += infos[i].valid_data;
    check(dds_return_loan(reader, samples, n), "dds_return_loan");
  }
  check(n, "dds_take");
  return count;
}

/* One per-agent topic read the rmw way; every type starts with `uint32 agent_id; uint32 seq`. */
typedef struct {
  const char* name;
  const dds_topic_descriptor_t* desc;
  bool (*plausible)(const void* sample); /* the fields after agent_id decode in place */
  dds_entity_t reader;
  bool* seen;
  uint32_t* last_seq; /* per agent, the newest seq heard */
  long agents_seen;
  unsigned long samples, bad;
  unsigned long skipped;   /* seq values jumped over after an agent's first sample: lost */
  unsigned long backwards; /* samples whose seq is not above the agent's previous one */
} agent_topic;

static bool plausible_telemetry(const void* p) {
  const swarm_msgs_msg_dds__AgentTelemetry_* s = p;
  return s->battery_v > 2.5 && s->battery_v < 4.3 && s->firmware_state <= 4;
}
static bool plausible_pose(const void* p) {
  const swarm_msgs_msg_dds__TrackerPose_* s = p;
  return s->stamp_s >= 0.0 && s->x_m > -1e3 && s->x_m < 1e3 && s->y_m > -1e3 && s->y_m < 1e3;
}
static bool plausible_command(const void* p) {
  const swarm_msgs_msg_dds__HeadingCommand_* s = p;
  return s->heading_rad > -10.0 && s->heading_rad < 10.0;
}
static bool plausible_sample(const void* p) {
  const swarm_msgs_msg_dds__PollutionSample_* s = p;
  return s->time_s >= 0.0 && s->reading == s->reading; /* not NaN */
}

/* Takes what `t` holds and marks the agents heard. */
static void take_agent_samples(agent_topic* t, long agents) {
  void* samples[BATCH] = {NULL};
  dds_sample_info_t infos[BATCH];
  int32_t n;
  while ((n = dds_take(t->reader, samples, infos, BATCH, BATCH)) > 0) {
    for (int32_t i = 0; i < n; i++) {
      if (!infos[i].valid_data) continue;
      t->samples++;
      const uint32_t id = ((const uint32_t*)samples[i])[0];
      const uint32_t seq = ((const uint32_t*)samples[i])[1];
      if (id >= (uint32_t)agents || !t->plausible(samples[i])) {
        t->bad++;
        continue;
      }
      if (!t->seen[id]) {
        t->agents_seen++;
      } else if (seq <= t->last_seq[id]) {
        t->backwards++;
      } else {
        t->skipped += seq - t->last_seq[id] - 1;
      }
      t->seen[id] = true;
      if (seq > t->last_seq[id]) t->last_seq[id] = seq;
    }
    check(dds_return_loan(t->reader, samples, n), "dds_return_loan");
  }
  check(n, "dds_take(per-agent topic)");
}

static void usage(void) {
  fprintf(stderr, "usage: rmw_reader --domain D --agents N --nodes K --timeout S\n");
  exit(2);
}

int main(int argc, char** argv) {
  long domain = -1, agents = -1, nodes = -1;
  double timeout_s = -1.0;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (strcmp(argv[i], "--domain") == 0)
      domain = strtol(argv[i + 1], NULL, 10);
    else if (strcmp(argv[i], "--agents") == 0)
      agents = strtol(argv[i + 1], NULL, 10);
    else if (strcmp(argv[i], "--nodes") == 0)
      nodes = strtol(argv[i + 1], NULL, 10);
    else if (strcmp(argv[i], "--timeout") == 0)
      timeout_s = strtod(argv[i + 1], NULL);
    else
      usage();
  }
  if (argc % 2 == 0 || domain < 0 || domain > 232 || agents <= 0 || nodes < 0 || timeout_s <= 0)
    usage();
  /* the keyless type, as rmw's sertype: nothing to key on, no type information to match */
  if (swarm_msgs_msg_dds__AgentTelemetry__desc.m_nkeys != 0 ||
      swarm_msgs_msg_dds__TrackerPose__desc.m_nkeys != 0 ||
      swarm_msgs_msg_dds__HeadingCommand__desc.m_nkeys != 0 ||
      swarm_msgs_msg_dds__PollutionSample__desc.m_nkeys != 0) {
    fprintf(stderr, "rmw_reader: built with a keyed per-agent type\n");
    return 2;
  }

  setvbuf(stdout, NULL, _IOFBF, 1 << 16);
  const double start = now_s();
  dds_qos_t* pqos = dds_create_qos();
  dds_qset_userdata(pqos, "enclave=/;", 10);
  const dds_entity_t pp = dds_create_participant((dds_domainid_t)domain, pqos, NULL);
  check(pp, "dds_create_participant");
  dds_delete_qos(pqos);
  const dds_entity_t rd_part = dds_create_reader(pp, DDS_BUILTIN_TOPIC_DCPSPARTICIPANT, NULL, NULL);
  const dds_entity_t rd_pub = dds_create_reader(pp, DDS_BUILTIN_TOPIC_DCPSPUBLICATION, NULL, NULL);
  const dds_entity_t rd_sub = dds_create_reader(pp, DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION, NULL, NULL);
  check(rd_part, "DCPSParticipant reader");
  check(rd_pub, "DCPSPublication reader");
  check(rd_sub, "DCPSSubscription reader");

  agent_topic topics[] = {
      {.name = "rt/swarm/agent_telemetry",
       .desc = &swarm_msgs_msg_dds__AgentTelemetry__desc,
       .plausible = plausible_telemetry},
      {.name = "rt/swarm/tracker_pose",
       .desc = &swarm_msgs_msg_dds__TrackerPose__desc,
       .plausible = plausible_pose},
      {.name = "rt/swarm/heading_command",
       .desc = &swarm_msgs_msg_dds__HeadingCommand__desc,
       .plausible = plausible_command},
      {.name = "rt/swarm/pollution_sample",
       .desc = &swarm_msgs_msg_dds__PollutionSample__desc,
       .plausible = plausible_sample},
  };
  const size_t n_topics = sizeof topics / sizeof topics[0];
  for (size_t t = 0; t < n_topics; t++) {
    dds_qos_t* tqos = xcdr1_qos();
    dds_qset_history(tqos, DDS_HISTORY_KEEP_LAST, 1000);
    topics[t].reader = make_reader(pp, topics[t].desc, topics[t].name, tqos);
    topics[t].seen = calloc((size_t)agents, sizeof(bool));
    topics[t].last_seq = calloc((size_t)agents, sizeof(uint32_t));
  }
  dds_qos_t* iqos = xcdr1_qos();
  dds_qset_history(iqos, DDS_HISTORY_KEEP_ALL, DDS_LENGTH_UNLIMITED);
  dds_qset_durability(iqos, DDS_DURABILITY_TRANSIENT_LOCAL);
  const dds_entity_t info = make_reader(pp, &rmw_dds_common_msg_dds__ParticipantEntitiesInfo__desc,
                                        "ros_discovery_info", iqos);
  dds_qos_t* cqos = xcdr1_qos();
  dds_qset_history(cqos, DDS_HISTORY_KEEP_LAST, 100);
  const dds_entity_t clock =
      make_reader(pp, &swarm_msgs_msg_dds__Clock__desc, "rt/swarm/clock", cqos);
  unsigned long clock_samples = 0;
  long node_msgs = 0;
  double done_at = -1.0;
  while (now_s() - start < timeout_s && (done_at < 0 || now_s() < done_at + 3.0)) {
    bool every_agent_heard = true;
    for (size_t t = 0; t < n_topics; t++) {
      take_agent_samples(&topics[t], agents);
      every_agent_heard = every_agent_heard && topics[t].agents_seen == agents;
    }
    /* ros_discovery_info: each message as it comes (a participant's newest is printed last) */
    void* msg = NULL;
    dds_sample_info_t msg_info;
    while (dds_take(info, &msg, &msg_info, 1, 1) == 1) {
      if (msg_info.valid_data) {
        print_node_msg(msg);
        node_msgs++;
      }
      check(dds_return_loan(info, &msg, 1), "dds_return_loan");
    }
    clock_samples += take_count(clock);
    if (done_at < 0 && node_msgs >= nodes && clock_samples > 0 && every_agent_heard)
      done_at = now_s();
    dds_sleepfor(DDS_MSECS(10));
  }

  printf("{\"kind\":\"self\",");
  dds_guid_t self;
  check(dds_get_guid(pp, &self), "dds_get_guid");
  print_guid("guid", self.v);
  printf("}\n");
  print_builtin(rd_part, true, "participant");
  print_builtin(rd_pub, false, "writer");
  print_builtin(rd_sub, false, "reader");
  for (size_t t = 0; t < n_topics; t++) {
    const agent_topic* a = &topics[t];
    printf("{\"kind\":\"agent_topic\"");
    print_text("topic", a->name);
    printf(
        ",\"agents_seen\":%ld,\"samples\":%lu,\"bad_samples\":%lu,\"skipped_seq\":%lu,"
        "\"backwards_seq\":%lu,\"matched\":%u,\"seconds\":%.3f}\n",
        a->agents_seen, a->samples, a->bad, a->skipped, a->backwards, matched(a->reader),
        now_s() - start);
  }
  printf("{\"kind\":\"keyless\",\"topic\":\"rt/swarm/clock\",\"samples\":%lu,\"matched\":%u}\n",
         clock_samples, matched(clock));
  fflush(stdout);
  dds_delete(pp);
  for (size_t t = 0; t < n_topics; t++) {
    free(topics[t].seen);
    free(topics[t].last_seq);
  }
  return done_at >= 0 ? 0 : 1;
}
