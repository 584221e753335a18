// Reads a `swarm run --record` MCAP file with the tools Foxglove itself uses (@mcap/core's
// indexed and streaming readers, @foxglove/rosmsg + rosmsg2-serialization for CDR), and checks
// it against the run's own outputs (issue #15, first "done means" line):
//   every channel has a ros2msg schema swarm_msgs/msg/X and `cdr` messages with
//   offered_qos_profiles; every message decodes from the embedded schema; the messages per topic
//   equal report.json's dds counts; the mission status ends done with report.json's end_reason;
//   the decoded telemetry equals telemetry.csv row for row; the
//   swarm_mission Metadata record (found through its Metadata Index) holds the mission file's
//   text and the run's seed and agent count, for `swarm replay`.
//
//   node record_mcap_test.mjs FILE.mcap RUN_DIR NODE_MODULES MISSION.yaml
import { readFileSync } from "node:fs";
import { createRequire } from "node:module";
import path from "node:path";

import { check, finish } from "../lib/checks.mjs";

const [file, runDir, modules, missionFile] = process.argv.slice(2);
const require = createRequire(path.join(modules, "noop.js"));
const { McapIndexedReader, McapStreamReader } = require("@mcap/core");
const { parse: parseMsg } = require("@foxglove/rosmsg");
const { MessageReader } = require("@foxglove/rosmsg2-serialization");
const fzstd = require("fzstd");

const decompressHandlers = {
  zstd: (buffer, size) => {
    const out = fzstd.decompress(buffer);
    if (BigInt(out.length) !== size) throw new Error(`zstd gave ${out.length}, chunk says ${size}`);
    return out;
  },
};

const bytes = new Uint8Array(readFileSync(file));
const report = JSON.parse(readFileSync(path.join(runDir, "report.json"), "utf8"));

// 1. The indexed reader: summary (Footer, Statistics, Chunk Indexes) and a seek by time.
const readable = {
  size: async () => BigInt(bytes.length),
  read: async (offset, size) => bytes.subarray(Number(offset), Number(offset + size)),
};
const indexed = await McapIndexedReader.Initialize({ readable, decompressHandlers });
check(indexed.header.profile === "ros2", `header profile "${indexed.header.profile}" is ros2`);
const expectedTopics = ["/swarm/agent_telemetry", "/swarm/clock", "/swarm/heading_command",
                        "/swarm/mission_status", "/swarm/pollution_sample", "/swarm/sim_control",
                        "/swarm/step_ack", "/swarm/tracker_pose"];
const channels = [...indexed.channelsById.values()];
check(JSON.stringify(channels.map((c) => c.topic).sort()) === JSON.stringify(expectedTopics),
      `channels ${channels.map((c) => c.topic)} are the run's 8 topics`);
const readers = new Map();  // channel id -> MessageReader from the embedded schema
for (const c of channels) {
  const s = indexed.schemasById.get(c.schemaId);
  const type = c.topic.split("/").pop().split("_").map((w) => w[0].toUpperCase() + w.slice(1)).join("");
  check(s !== undefined && s.name === `swarm_msgs/msg/${type}` && s.encoding === "ros2msg",
        `${c.topic}: schema ${s && s.name} (${s && s.encoding}) is swarm_msgs/msg/${type} ros2msg`);
  check(c.messageEncoding === "cdr", `${c.topic}: message encoding ${c.messageEncoding}`);
  const qos = c.metadata.get("offered_qos_profiles") || "";
  check(/^- history: [12]\n  depth: \d+\n  reliability: 1\n  durability: [12]\n/.test(qos),
        `${c.topic}: offered_qos_profiles is a rosbag2 QoS list: ${JSON.stringify(qos)}`);
  const text = new TextDecoder().decode(s.data);
  readers.set(c.id, new MessageReader(parseMsg(text, { ros2: true })));
}
const stats = indexed.statistics;
check(stats !== undefined && indexed.chunkIndexes.length === stats.chunkCount &&
      stats.chunkCount > 1, `statistics: ${stats && stats.chunkCount} chunks, indexes ${indexed.chunkIndexes.length}`);

// The mission, as `swarm replay` reads it: one swarm_mission record, through the summary's index.
check(indexed.metadataIndexes.length === 1 && indexed.metadataIndexes[0].name === "swarm_mission" &&
      stats.metadataCount === 1, `metadata indexes: ${indexed.metadataIndexes.map((m) => m.name)}`);
const missions = [];
for await (const m of indexed.readMetadata({ name: "swarm_mission" })) missions.push(m.metadata);
check(missions.length === 1, `readMetadata found ${missions.length} swarm_mission records`);
const mission = missions[0] || new Map();
check(mission.get("mission_yaml") === readFileSync(missionFile, "utf8"),
      `swarm_mission's mission_yaml is ${missionFile} (${(mission.get("mission_yaml") || "").length} bytes)`);
check(mission.get("seed") === String(report.seed) &&
      mission.get("agents") === String(report.agents.length) && mission.get("mission") === report.mission,
      `swarm_mission: mission ${mission.get("mission")}, seed ${mission.get("seed")}, agents ${mission.get("agents")}, ` +
      `as report.json (${report.mission}, ${report.seed}, ${report.agents.length})`);
check(/^\d+\.\d+\.\d+$/.test(mission.get("swarm_version") || ""), `swarm_version ${mission.get("swarm_version")}`);

const byTopic = new Map(expectedTopics.map((t) => [t, []]));
let lastLogTime = -1n, inFileOrder = true, badHeaders = 0;
for await (const m of indexed.readMessages()) {
  const c = indexed.channelsById.get(m.channelId);
  if (m.logTime < lastLogTime) inFileOrder = false;
  lastLogTime = m.logTime;
  const d = m.data;
  // XCDR1 little-endian encapsulation 0x00 0x01, then the options, whose last two bits Cyclone
  // sets to the padding bytes at the end (DDS-XTypes 1.3, 7.6.3.1.2)
  if (!(d[0] === 0 && d[1] === 1 && d[2] === 0 && (d[3] & ~3) === 0) && badHeaders++ < 3)
    console.log(`${c.topic}: encapsulation header ${[...d.subarray(0, 4)]}`);
  let decoded;
  try { decoded = readers.get(m.channelId).readMessage(d); } catch (e) { decoded = e; }
  if (decoded instanceof Error) check(false, `${c.topic}: message ${m.sequence} decodes: ${decoded.message}`);
  byTopic.get(c.topic).push({ logTime: m.logTime, msg: decoded });
}
check(badHeaders === 0, `every payload starts with the XCDR1 little-endian header (${badHeaders} do not)`);
check(inFileOrder, "messages come in log-time order (simulated time)");
check(BigInt([...byTopic.values()].reduce((n, l) => n + l.length, 0)) === stats.messageCount,
      `every message of the statistics (${stats.messageCount}) is read through the indexes`);

// 2. The streaming reader with CRC validation: same file, every record, no error.
const stream = new McapStreamReader({ decompressHandlers, validateCrcs: true });
stream.append(bytes);
let streamed = 0, dataEnd = false;
let streamedMetadata = 0;
for (let r; (r = stream.nextRecord());) {
  if (r.type === "Message") streamed++;
  if (r.type === "Metadata") streamedMetadata++;
  if (r.type === "DataEnd") dataEnd = r.dataSectionCrc !== 0;
}
check(stream.done(), "the stream reader reaches the end magic");
check(dataEnd, "DataEnd carries a data section CRC");
check(BigInt(streamed) === stats.messageCount && streamedMetadata === 1,
      `stream reader: ${streamed} messages, ${streamedMetadata} metadata record`);

// 3. Counts per topic against report.json's dds counts (the pond's and the server's own).
const dds = report.dds;
const count = (t) => byTopic.get(t).length;
check(count("/swarm/agent_telemetry") === dds.telemetry_sent &&
      dds.telemetry_sent === dds.telemetry_received,
      `telemetry: ${count("/swarm/agent_telemetry")} recorded, ${dds.telemetry_sent} sent, ${dds.telemetry_received} received`);
check(count("/swarm/tracker_pose") === dds.tracker_sent,
      `tracker poses: ${count("/swarm/tracker_pose")} recorded, ${dds.tracker_sent} sent`);
check(count("/swarm/pollution_sample") === dds.samples_sent,
      `samples: ${count("/swarm/pollution_sample")} recorded, ${dds.samples_sent} sent`);
check(count("/swarm/heading_command") === dds.commands_sent,
      `commands: ${count("/swarm/heading_command")} recorded, ${dds.commands_sent} sent`);
// one clock per step 1..N and the end-of-run one (paused); one ack per step and the "ready"
const clocks = byTopic.get("/swarm/clock").map(({ msg }) => msg);
const steps = clocks.filter((c) => !c.paused).map((c) => Number(c.step));
check(steps.every((s, i) => s === i + 1) && clocks.length === steps.length + 1 &&
      clocks[clocks.length - 1].paused, `clock: steps 1..${steps.length} and the end of the run`);
check(Math.abs(clocks[clocks.length - 1].time_s - report.sim_time_s) < 1e-9,
      `the last clock is at the run's end, ${report.sim_time_s} s`);
check(count("/swarm/step_ack") === steps.length + 1, `step acks: ${count("/swarm/step_ack")}`);
for (const [t, n] of Object.entries(report.record.messages))
  check(count(t) === n, `${t}: ${count(t)} read, the recorder counted ${n}`);
// The server's mission status: each sample the server sent, time never going back, the last
// one (only) done, with the run's end_reason (mission_server/server_status.cpp).
const statuses = byTopic.get("/swarm/mission_status").map(({ msg }) => msg);
const last = statuses[statuses.length - 1] || {};
check(statuses.length === dds.status_sent && statuses.length > 1,
      `mission status: ${statuses.length} recorded, ${dds.status_sent} sent`);
check(statuses.every((s, i) => i === 0 || s.time_s >= statuses[i - 1].time_s) &&
      statuses.filter((s) => s.done).length === 1 && last.done,
      "mission status: in time order, and only the last one done");
// once a simulated second: a sample in the same phase as the one before comes at the first
// whole second after it (lockstep: at it, within the clock's rounding); only a phase change
// comes between
let offTick = 0;
for (let i = 1; i < statuses.length - 1; i++) {
  const next = Math.floor(statuses[i - 1].time_s + 1e-6) + 1;
  const t = statuses[i].time_s;
  if (statuses[i].phase === statuses[i - 1].phase ? Math.abs(t - next) > 1e-6 : t > next + 1e-6)
    if (offTick++ < 3) console.log(`mission status ${i}: ${statuses[i].phase} at ${t} s, after ${statuses[i - 1].time_s} s`);
}
check(offTick === 0 && statuses[0].time_s === clocks[0].time_s,
      `mission status from the first step (${statuses[0] && statuses[0].time_s} s) once a second ` +
      `and on phase changes (${statuses.map((s) => s.phase).filter((p, i, a) => p !== a[i - 1]).join(", ")}; ${offTick} off)`);
check(last.end_reason === report.end_reason && last.phase === "done" &&
      Math.abs(last.time_s - report.sim_time_s) < 1e-9,
      `the last mission status: ${last.phase}, "${last.end_reason}" at ${last.time_s} s, as report.json ` +
      `(${report.end_reason} at ${report.sim_time_s} s)`);

// 4. Log time is the simulated time: each clock sample at its own time_s; each telemetry sample
// of a lockstep step at that step's time.
for (const { logTime, msg } of byTopic.get("/swarm/clock"))
  if (!msg.paused) check(logTime === BigInt(Math.round(msg.time_s * 1e9)), `clock ${msg.step} at ${logTime} ns, time_s ${msg.time_s}`);
let telemetryAtItsTime = 0;
for (const { logTime, msg } of byTopic.get("/swarm/agent_telemetry"))
  if (logTime === BigInt(Math.round(msg.time_s * 1e9))) telemetryAtItsTime++;
check(telemetryAtItsTime === count("/swarm/agent_telemetry"),
      `telemetry at its own time_s: ${telemetryAtItsTime} of ${count("/swarm/agent_telemetry")}`);

// 5. Decoded telemetry equals telemetry.csv row for row (C++ ostream's default 6 significant
// digits, as sim/sim_report.cpp writes them; both sorted by agent and seq).
function formatLikeOstream(x) {
  if (Number.isInteger(x) && Math.abs(x) < 1e6) return String(x);
  if (x === 0) return "0";
  const exp = Math.floor(Math.log10(Math.abs(Number(x.toPrecision(6)))));
  if (exp < -4 || exp >= 6) {  // %g: exponent form below 1e-4 and from 1e6
    const [m, e] = x.toExponential(5).split("e");
    const mant = m.includes(".") ? m.replace(/0+$/, "").replace(/\.$/, "") : m;
    const n = Math.abs(Number(e));
    return `${mant}e${Number(e) < 0 ? "-" : "+"}${n < 10 ? "0" : ""}${n}`;
  }
  const s = x.toFixed(Math.max(0, 5 - exp));
  return s.includes(".") ? s.replace(/0+$/, "").replace(/\.$/, "") : s;
}
const health = ["running", "browned_out", "booting", "failsafe", "off"];
const csvLines = readFileSync(path.join(runDir, "telemetry.csv"), "utf8").trim().split("\n");
const header = csvLines[0].split(",");
const key = (r) => [Number(r[0]), Number(r[1])];
const cmp = (a, b) => key(a)[0] - key(b)[0] || key(a)[1] - key(b)[1];
const csvRows = csvLines.slice(1).map((l) => l.split(",")).sort(cmp);
const fields = header.filter((h) => h !== "firmware_state");
const mcapRows = byTopic.get("/swarm/agent_telemetry").map(({ msg }) => header.map((h) =>
  h === "firmware_state" ? health[msg.firmware_state] : formatLikeOstream(msg[h]))).sort(cmp);
check(csvRows.length === mcapRows.length, `telemetry.csv has ${csvRows.length} rows, the MCAP file ${mcapRows.length}`);
let differing = 0;
for (let i = 0; i < Math.min(csvRows.length, mcapRows.length); i++) {
  if (csvRows[i].join(",") !== mcapRows[i].join(",")) {
    if (differing++ < 5) console.log(`row ${i}: csv ${csvRows[i].join(",")}\n      mcap ${mcapRows[i].join(",")}`);
  }
}
check(differing === 0, `telemetry rows equal to telemetry.csv (${differing} differ; fields ${fields.length + 1})`);

console.log(`topics: ${expectedTopics.map((t) => `${t} ${count(t)}`).join(", ")}`);
console.log(`${bytes.length} bytes, ${stats.chunkCount} chunks, ${stats.messageCount} messages`);
finish();
