// Issue #15 item 3, "done means": Foxglove's own npm client (@foxglove/ws-protocol, over the ws
// package) connects to `swarm run --serve`'s Foxglove WebSocket server once per subprotocol
// (foxglove.websocket.v1, foxglove.sdk.v1), and checks: the subprotocol is the one asked for;
// serverInfo has the "time" capability; the advertisement names every topic of the run with
// encoding cdr, a ros2msg schema swarm_msgs/msg/X that @foxglove/rosmsg parses; the agent
// telemetry subscribed to decodes with @foxglove/rosmsg2-serialization from that schema, at
// least 10 samples, whose simulated time (time_s and the frames' log time) advances, and
// time frames (0x02) advance too; the server's own JSON channels: /swarm/scene
// (foxglove.SceneUpdate, the pond and one arrow per agent) and /swarm/camera
// (foxglove.CompressedImage, a JPEG); after an unsubscribe no more messages arrive. A client
// that offers no Foxglove subprotocol is refused at the handshake.
//
//   node foxglove_live_test.mjs WS_URL NODE_MODULES
import { createRequire } from "node:module";
import path from "node:path";

import { check, finish } from "../../lib/checks.mjs";

const [url, modules] = process.argv.slice(2);
const require = createRequire(path.join(modules, "noop.js"));
const { FoxgloveClient } = require("@foxglove/ws-protocol");
const { parse: parseMsg } = require("@foxglove/rosmsg");
const { MessageReader } = require("@foxglove/rosmsg2-serialization");
const WebSocket = require("ws");

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const ros2Topics = ["/swarm/agent_telemetry", "/swarm/clock", "/swarm/heading_command",
                    "/swarm/mission_status", "/swarm/pollution_sample", "/swarm/sim_control",
                    "/swarm/step_ack", "/swarm/tracker_pose"];
const expectedTopics = [...ros2Topics, "/swarm/camera", "/swarm/scene"].sort();
const agents = 8;  // missions/pond_survey.yaml

async function session(subprotocol) {
  const ws = new WebSocket(url, [subprotocol]);
  const client = new FoxgloveClient({ ws });
  const got = { info: null, channels: [], telemetry: [], times: [], errors: [] };
  const opened = new Promise((resolve, reject) => {
    client.on("open", resolve);
    client.on("error", (e) => { got.errors.push(String(e)); reject(e); });
  });
  client.on("serverInfo", (i) => { got.info = i; });
  client.on("advertise", (c) => got.channels.push(...c));
  client.on("time", (t) => got.times.push(t.timestamp));
  await opened;
  check(ws.protocol === subprotocol, `${subprotocol}: negotiated '${ws.protocol}'`);
  for (let i = 0; i < 100 && (got.info === null || got.channels.length === 0); i++) await sleep(50);
  check(got.info !== null && got.info.capabilities.includes("time"),
        `${subprotocol}: serverInfo with the time capability: ${JSON.stringify(got.info)}`);
  const topics = got.channels.map((c) => c.topic).sort();
  check(JSON.stringify(topics) === JSON.stringify(expectedTopics),
        `${subprotocol}: advertised ${topics}`);
  const readers = new Map();
  for (const c of got.channels.filter((c) => ros2Topics.includes(c.topic))) {
    const type = c.topic.split("/").pop().split("_").map((w) => w[0].toUpperCase() + w.slice(1)).join("");
    check(c.encoding === "cdr" && c.schemaEncoding === "ros2msg" &&
          c.schemaName === `swarm_msgs/msg/${type}`,
          `${c.topic}: ${c.encoding} ${c.schemaEncoding} ${c.schemaName}`);
    try {
      readers.set(c.id, new MessageReader(parseMsg(c.schema, { ros2: true })));
    } catch (e) {
      check(false, `${c.topic}: schema does not parse: ${e}`);
    }
  }
  const json = (topic, name) => {
    const c = got.channels.find((c) => c.topic === topic);
    check(c && c.encoding === "json" && c.schemaEncoding === "jsonschema" && c.schemaName === name,
          `${topic}: json ${name}: ${JSON.stringify(c && { ...c, schema: undefined })}`);
    try { JSON.parse(c.schema); } catch (e) { check(false, `${topic}: schema is not JSON: ${e}`); }
    return c;
  };
  const scene = json("/swarm/scene", "foxglove.SceneUpdate");
  const camera = json("/swarm/camera", "foxglove.CompressedImage");
  const telemetry = got.channels.find((c) => c.topic === "/swarm/agent_telemetry");
  if (!telemetry || !scene || !camera) return;
  const subscription = client.subscribe(telemetry.id);
  const sceneSub = client.subscribe(scene.id), cameraSub = client.subscribe(camera.id);
  const scenes = [], images = [];
  const text = new TextDecoder();
  client.on("message", ({ subscriptionId, timestamp, data }) => {
    const bytes = new Uint8Array(data.buffer, data.byteOffset, data.byteLength);
    if (subscriptionId === sceneSub) return scenes.push({ logTime: timestamp, m: JSON.parse(text.decode(bytes)) });
    if (subscriptionId === cameraSub) return images.push(JSON.parse(text.decode(bytes)));
    if (subscriptionId !== subscription) return check(false, `message of subscription ${subscriptionId}`);
    try {
      const m = readers.get(telemetry.id).readMessage(data);
      got.telemetry.push({ logTime: timestamp, timeS: m.time_s, agent: m.agent_id });
    } catch (e) {
      check(false, `${subprotocol}: telemetry does not decode: ${e}`);
    }
  });
  for (let i = 0; i < 200 && (got.telemetry.length < 40 || scenes.length < 3 || images.length < 1); i++)
    await sleep(50);
  client.unsubscribe(sceneSub);
  client.unsubscribe(cameraSub);
  client.unsubscribe(subscription);
  await sleep(500);  // what was on the wire already
  const atUnsubscribe = got.telemetry.length;
  await sleep(1000);
  check(got.telemetry.length === atUnsubscribe,
        `${subprotocol}: ${got.telemetry.length - atUnsubscribe} messages after unsubscribe`);
  client.close();

  const t = got.telemetry;
  check(t.length >= 10, `${subprotocol}: ${t.length} telemetry samples decoded (>= 10)`);
  const logTimes = t.map((s) => s.logTime);
  const ordered = logTimes.every((v, i) => i === 0 || v >= logTimes[i - 1]);
  check(ordered, `${subprotocol}: log times never go back`);
  if (t.length >= 2) {
    check(t.at(-1).logTime > t[0].logTime, `${subprotocol}: log time advances`);
    check(Math.max(...t.map((s) => s.timeS)) > Math.min(...t.map((s) => s.timeS)),
          `${subprotocol}: time_s advances`);
    // log time is the simulated time of the step: within a step (0.1 s) of the agent's clock
    const off = Math.max(...t.map((s) => Math.abs(Number(s.logTime) / 1e9 - s.timeS)));
    check(off <= 0.5, `${subprotocol}: log time within 0.5 s of time_s (worst ${off.toFixed(3)} s)`);
  }
  // the 3D scene: the pond and every agent as an arrow, advancing in simulated time
  check(scenes.length >= 3, `${subprotocol}: ${scenes.length} scene updates (>= 3)`);
  const last = scenes.at(-1)?.m.entities ?? [];
  const arrows = last.filter((e) => /^agent_\d+$/.test(e.id) && e.arrows.length === 1);
  check(arrows.length === agents, `${subprotocol}: ${arrows.length} agent arrows in the scene (${agents})`);
  check(last.some((e) => e.id === "pond" && e.lines.length >= 1 && e.lines[0].points.length >= 4),
        `${subprotocol}: the pond's outline is in the scene`);
  check(arrows.every((e) => e.frame_id === "pond" && Number.isFinite(e.arrows[0].pose.position.x)),
        `${subprotocol}: agent arrows are finite, in frame pond`);
  check(scenes.length >= 2 && scenes.at(-1).logTime > scenes[0].logTime,
        `${subprotocol}: scene log time advances`);
  // the camera: a JPEG (or PNG without libjpeg) frame
  const image = images[0];
  const head = image ? Buffer.from(image.data, "base64").subarray(0, 3).toString("hex") : "";
  check(image && ((image.format === "jpeg" && head === "ffd8ff") || (image.format === "png" && head === "89504e")),
        `${subprotocol}: camera frame ${image?.format} starting ${head}`);
  const times = got.times;
  check(times.length >= 2 && times.at(-1) > times[0] &&
        times.every((v, i) => i === 0 || v >= times[i - 1]),
        `${subprotocol}: ${times.length} time frames, advancing`);
  console.log(`${subprotocol}: ${t.length} telemetry samples from ${new Set(t.map((s) => s.agent)).size} ` +
              `agents, sim time ${t[0]?.timeS.toFixed(1)} -> ${t.at(-1)?.timeS.toFixed(1)} s, ` +
              `${times.length} time frames, ${scenes.length} scenes, ${images.length} camera frames ` +
              `(${image ? Buffer.from(image.data, "base64").length : 0} bytes)`);
}

// no Foxglove subprotocol offered: refused at the handshake
const refused = await new Promise((resolve) => {
  const ws = new WebSocket(url, ["not.foxglove"]);
  ws.on("open", () => { ws.close(); resolve(null); });
  ws.on("unexpected-response", (_req, res) => { resolve(res.statusCode); });
  ws.on("error", () => resolve(-1));
});
check(refused === 400, `a client without a Foxglove subprotocol gets 400 (got ${refused})`);

await Promise.all([session("foxglove.websocket.v1"), session("foxglove.sdk.v1")]);
finish();
