/* c_subscriber: an outside subscriber in plain C, built only from idl/swarm_agent.idl (idlc)
 * and the Cyclone DDS C API. Counts the distinct agents on rt/swarm/agent_telemetry.
 *
 *   c_subscriber --expect N --timeout S [--domain D]
 *
 * Prints one line per newly seen agent_id, then one JSON line
 *   {"vendor":"cyclone-c","agents_seen":K,"first_sample_s":T1,"all_seen_s":T2,"decode_errors":E}
 * (times in seconds since start; null when it did not happen) and exits 0 iff all N agents
 * were seen within S seconds and every sample decoded to what tests/interop's
 * telemetry_publisher sends (u1 0.5, u2 -0.25, battery_v 3.7, firmware_state id % 5,
 * brownouts id, commands_rejected 2 id + 1). Use CYCLONEDDS_URI=file://.../idl/cyclonedds.xml on
 * loopback. */
#include <inttypes.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "dds/dds.h"
#include "swarm_agent.h"

#define BATCH 64

/* Open-addressing set of agent ids (power-of-two capacity, at most half full). */
typedef struct {
  uint32_t* slots;
  bool* used;
  size_t capacity;
  size_t count;
} id_set;

static bool id_set_init(id_set* set, size_t expected) {
  set->capacity = 64;
  while (set->capacity < 2 * expected + 2) set->capacity *= 2;
  set->slots = calloc(set->capacity, sizeof *set->slots);
  set->used = calloc(set->capacity, sizeof *set->used);
  set->count = 0;
  return set->slots != NULL && set->used != NULL;
}

/* Returns true when id was not in the set yet (and adds it). */
static bool id_set_add(id_set* set, uint32_t id) {
  if (2 * (set->count + 1) > set->capacity) return false; /* full: more agents than expected */
  size_t i = (id * 2654435761u) & (set->capacity - 1);
  while (set->used[i]) {
    if (set->slots[i] == id) return false;
    i = (i + 1) & (set->capacity - 1);
  }
  set->used[i] = true;
  set->slots[i] = id;
  set->count++;
  return true;
}

/* What telemetry_publisher writes: any other value means a field was decoded wrongly. */
/* --verify sim: a real simulation's telemetry, checked for physical plausibility instead. */
static int verify_sim = 0;

static bool decoded_as_sent(const swarm_msgs_msg_dds__AgentTelemetry_* s) {
  const uint32_t id = s->agent_id;
  if (verify_sim)
    return s->battery_v >= 2.5 && s->battery_v <= 4.3 && s->soc >= 0.0 && s->soc <= 1.0 &&
           s->firmware_state <= 4 && s->u1 >= 0.0 && s->u1 <= 0.5 && s->u2 >= 0.0 && s->u2 <= 0.5;
  return s->u1 == 0.5 && s->u2 == -0.25 && s->battery_v == 3.7 && s->soc == 1.0 &&
         s->firmware_state == id % 5 && s->brownouts == id && s->commands_rejected == 2 * id + 1;
}

static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static void usage(void) {
  fprintf(stderr, "usage: c_subscriber --expect N --timeout S [--domain D]\n");
  exit(2);
}

static void check(dds_return_t rc, const char* call) {
  if (rc < 0) {
    fprintf(stderr, "c_subscriber: %s failed: %s\n", call, dds_strretcode(rc));
    exit(2);
  }
}

static void print_time(const char* key, double t, bool known) {
  if (known) {
    printf("\"%s\":%.3f", key, t);
  } else {
    printf("\"%s\":null", key);
  }
}

int main(int argc, char** argv) {
  long expect = -1;
  double timeout_s = -1.0;
  long domain = 0;
  for (int i = 1; i < argc; i++) {
    if (i + 1 >= argc) usage();
    if (strcmp(argv[i], "--verify") == 0 && i + 1 < argc) {
      verify_sim = strcmp(argv[++i], "sim") == 0;
    } else if (strcmp(argv[i], "--expect") == 0) {
      expect = strtol(argv[++i], NULL, 10);
    } else if (strcmp(argv[i], "--timeout") == 0) {
      timeout_s = strtod(argv[++i], NULL);
    } else if (strcmp(argv[i], "--domain") == 0) {
      domain = strtol(argv[++i], NULL, 10);
    } else {
      usage();
    }
  }
  if (expect < 0 || timeout_s <= 0.0 || domain < 0 || domain > 232) usage();

  setvbuf(stdout, NULL, _IOLBF, 0);
  const double start = now_s();
  dds_entity_t participant = dds_create_participant((dds_domainid_t)domain, NULL, NULL);
  check(participant, "dds_create_participant");
  dds_entity_t topic = dds_create_topic(participant, &swarm_msgs_msg_dds__AgentTelemetry__desc,
                                        "rt/swarm/agent_telemetry", NULL, NULL);
  check(topic, "dds_create_topic");
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  /* keyless topic: one history holds every agent's samples; keep all, this loop takes them */
  dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, DDS_LENGTH_UNLIMITED);
  dds_entity_t reader = dds_create_reader(participant, topic, qos, NULL);
  check(reader, "dds_create_reader");
  dds_delete_qos(qos);

  dds_entity_t waitset = dds_create_waitset(participant);
  check(waitset, "dds_create_waitset");
  dds_entity_t condition = dds_create_readcondition(reader, DDS_ANY_STATE);
  check(condition, "dds_create_readcondition");
  check(dds_waitset_attach(waitset, condition, 0), "dds_waitset_attach");

  id_set seen;
  if (!id_set_init(&seen, (size_t)expect)) return 2;
  bool any = false;
  double first_sample_s = 0.0;
  double all_seen_s = 0.0;
  bool all_seen = expect == 0;
  unsigned long decode_errors = 0;

  while (!all_seen) {
    const double left_s = start + timeout_s - now_s();
    if (left_s <= 0.0) break;
    const double wait_s = left_s < 0.1 ? left_s : 0.1;
    check(dds_waitset_wait(waitset, NULL, 0, (dds_duration_t)(wait_s * 1e9)), "dds_waitset_wait");
    void* samples[BATCH] = {NULL};
    dds_sample_info_t infos[BATCH];
    int32_t n;
    while ((n = dds_take(reader, samples, infos, BATCH, BATCH)) > 0) {
      const double t = now_s() - start;
      for (int32_t i = 0; i < n; i++) {
        if (!infos[i].valid_data) continue;
        const swarm_msgs_msg_dds__AgentTelemetry_* s = samples[i];
        if (!decoded_as_sent(s)) decode_errors++;
        if (!any) {
          any = true;
          first_sample_s = t;
        }
        if (id_set_add(&seen, s->agent_id)) {
          printf("agent_id %" PRIu32 " first seen at %.3f s (%zu/%ld)\n", s->agent_id, t,
                 seen.count, expect);
          if ((long)seen.count >= expect && !all_seen) {
            all_seen = true;
            all_seen_s = t;
          }
        }
      }
      check(dds_return_loan(reader, samples, n), "dds_return_loan");
      if (n < BATCH) break;
    }
    check(n, "dds_take");
  }

  printf("{\"vendor\":\"cyclone-c\",\"agents_seen\":%zu,", seen.count);
  print_time("first_sample_s", first_sample_s, any);
  printf(",");
  print_time("all_seen_s", all_seen_s, all_seen);
  printf(",\"decode_errors\":%lu}\n", decode_errors);
  fflush(stdout);
  dds_delete(participant);
  free(seen.slots);
  free(seen.used);
  return all_seen && decode_errors == 0 ? 0 : 1;
}
