#!/usr/bin/env python3
"""Asserts on what tests/interop/rmw_reader printed about a live swarm run (rmw_wire.sh):

- every participant of the run (N agents, pond, server, recorder) has USER_DATA "enclave=/;";
- every reader and writer of those participants has USER_DATA "typehash=<hash>;" with the hash
  dds/type_hash.h computes for its type (print_type_hashes);
- keyless, XCDR1 readers (rmw's way) receive rt/swarm/clock and every agent's samples of each
  per-agent topic (agent_telemetry, tracker_pose, heading_command, pollution_sample), matched
  with every writer of it (KEYED_TOPICS_REACH_ROS2);
- ros_discovery_info names the nodes /swima_pond and /swima_mission_server, each in its own
  participant (gid = that participant's GUID) with exactly that participant's readers and
  writers (ros_discovery_info's own writer aside, as rmw leaves it out).

  rmw_wire_check.py --reader FILE.jsonl --hashes FILE --agents N
"""
import argparse
import collections
import json
import sys

# Cyclone 0.10.2 (master too) never matches a keyed writer with a keyless reader: the DDSI
# entity kinds WITH_KEY and NO_KEY must agree (ddsi_entity_match.c, topickind_qos_match_p_lock).
# rmw_cyclonedds makes every reader keyless. The per-agent topics were keyed by agent_id and
# reached no ROS 2 node; they are keyless now (idl/swarm_agent.idl), so the check requires
# every agent's samples on each. False asserts the old state: no keyed writer matched.
KEYED_TOPICS_REACH_ROS2 = True
# per-agent topic -> (its writers in the run: one per agent or one for all, and whether an
# agent's seq counts up by one per sample: telemetry and pose carry the step, the sample its
# own count; a command's seq is the step the server decided on, which real time may skip)
AGENT_TOPICS = {"rt/swarm/agent_telemetry": ("agents", True),
                "rt/swarm/pollution_sample": ("agents", True),
                "rt/swarm/tracker_pose": (1, True), "rt/swarm/heading_command": (1, False)}
NODES = {"swima-pond": "swima_pond", "swima-mission-server": "swima_mission_server"}
DISCOVERY_TOPIC = "ros_discovery_info"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--reader", required=True)
    ap.add_argument("--hashes", required=True)
    ap.add_argument("--agents", type=int, required=True)
    a = ap.parse_args()
    hashes = dict(line.split() for line in open(a.hashes) if line.strip())
    lines = [json.loads(l) for l in open(a.reader) if l.startswith("{")]
    by_kind = collections.defaultdict(list)
    for l in lines:
        by_kind[l["kind"]].append(l)
    failures = []

    def check(ok, what):
        if not ok:
            failures.append(what)

    self_guid = by_kind["self"][0]["guid"] if by_kind["self"] else None
    run = {p["guid"]: p for p in by_kind["participant"] if p["guid"] != self_guid}
    names = collections.Counter(
        "swima-agent-*" if p.get("name", "").startswith("swima-agent-") else p.get("name")
        for p in run.values())
    print(f"participants of the run: {len(run)} {dict(names)}")
    check(names == {"swima-agent-*": a.agents, "swima-pond": 1, "swima-mission-server": 1,
                    "swima-recorder": 1}, f"participants {dict(names)}")
    for p in run.values():
        check(p["user_data"] == "enclave=/;", f"participant {p.get('name')}: {p['user_data']!r}")
    enclaves = sum(p["user_data"] == "enclave=/;" for p in run.values())
    print(f"USER_DATA enclave=/; on {enclaves}/{len(run)} participants")

    endpoints = [e for e in by_kind["writer"] + by_kind["reader"] if e["participant"] in run]
    per_type = collections.Counter()
    for e in endpoints:
        expected = hashes.get(e["type"])
        check(expected is not None, f"{e['kind']} of unknown type {e['type']}")
        ok = expected is not None and e["user_data"] == f"typehash={expected};"
        check(ok, f"{e['kind']} {e['topic']} ({e['type']}): {e['user_data']!r}")
        per_type[(e["type"], ok)] += 1
    matching = sum(n for (t, ok), n in per_type.items() if ok)
    print(f"typehash equal to the computed one on {matching}/{len(endpoints)} readers and writers")
    for (t, ok), n in sorted(per_type.items()):
        print(f"  {n:4d} {'ok ' if ok else 'BAD'} {t} {hashes.get(t, '?')}")

    for k in by_kind["keyless"]:
        print(f"keyless XCDR1 reader on {k['topic']}: {k['samples']} samples from "
              f"{k['matched']} matched writers")
        check(k["samples"] > 0 and k["matched"] >= 1, f"keyless reader on {k['topic']}: {k}")
    check(len(by_kind["keyless"]) == 1, "a keyless reader of the clock")
    got = {t["topic"]: t for t in by_kind["agent_topic"]}
    check(set(got) == set(AGENT_TOPICS), f"per-agent topics read: {sorted(got)}")
    for topic, (expected, counts_up) in AGENT_TOPICS.items():
        t = got.get(topic, {})
        writers = sum(e["topic"] == topic and e["participant"] in run for e in by_kind["writer"])
        expected_writers = a.agents if expected == "agents" else expected
        print(f"keyless XCDR1 reader on {topic}: {t.get('agents_seen')}/{a.agents} agents, "
              f"{t.get('samples')} samples, {t.get('bad_samples')} implausible, "
              f"{t.get('skipped_seq')} seq skipped, {t.get('backwards_seq')} backwards, matched "
              f"{t.get('matched')} of the {writers} writers discovered")
        check(writers == expected_writers, f"{topic}: {writers} writers discovered")
        if KEYED_TOPICS_REACH_ROS2:
            check(t.get("agents_seen") == a.agents, f"{topic}: the keyless reader missed agents")
            check(t.get("matched") == writers, f"{topic}: matched {t.get('matched')} of {writers}")
            check(t.get("bad_samples") == 0 and t.get("samples", 0) > 0, f"{topic}: samples {t}")
            # nothing lost once an agent is heard, and each agent's samples in order
            check(t.get("backwards_seq") == 0, f"{topic}: samples out of order {t}")
            check(not counts_up or t.get("skipped_seq") == 0, f"{topic}: samples lost {t}")
        else:
            check(t.get("matched") == 0 and t.get("samples") == 0,
                  f"{topic}: a writer matched a keyless reader: set KEYED_TOPICS_REACH_ROS2")

    newest = {n["participant"]: n for n in by_kind["node"]}  # printed in arrival order
    guid_of = {p.get("name"): g for g, p in run.items()}
    for pname, node in NODES.items():
        g = guid_of.get(pname)
        info = newest.get(g)
        check(info is not None, f"no ros_discovery_info node for {pname}")
        if info is None:
            continue
        mine = [e for e in endpoints if e["participant"] == g and e["topic"] != DISCOVERY_TOPIC]
        readers = {e["guid"] for e in mine if e["kind"] == "reader"}
        writers = {e["guid"] for e in mine if e["kind"] == "writer"}
        check(info["namespace"] == "/" and info["name"] == node, f"node {info}")
        check(set(info["readers"]) == readers, f"{node} readers {info['readers']} != {readers}")
        check(set(info["writers"]) == writers, f"{node} writers {info['writers']} != {writers}")
        print(f"ros_discovery_info: {info['namespace']}{info['name']} in {pname} "
              f"({len(info['readers'])} readers, {len(info['writers'])} writers)")
    others = [n["name"] for g, n in newest.items() if run.get(g, {}).get("name") not in NODES]
    check(not others, f"nodes from other participants: {others}")

    for f in failures[:30]:
        print("FAIL:", f)
    if failures:
        print(f"FAIL: {len(failures)} checks")
        return 1
    print("ok: the wire as rmw_cyclonedds writes it")
    return 0


if __name__ == "__main__":
    sys.exit(main())
