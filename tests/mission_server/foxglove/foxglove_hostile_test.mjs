// Issue #15, "done means": a WebSocket client sending garbage, huge frames or subscribing to
// unknown channels does not disturb the run. While a lockstep run goes on, against its Foxglove
// server (foxglove_hostile_test.sh compares the run's telemetry.csv with a run without one):
//   - garbage text, random binary, JSON that is not an object, a 20,000-deep nested array, an
//     unsupported op, a subscribe to unknown channel ids, an unsubscribe of an unknown id, a
//     duplicate subscription: each is answered with an error status message (level 2), and the
//     connection stays open;
//   - a 1 MiB frame (over the 64 KiB limit) gets its connection closed (1009);
//   - a client that subscribes to every channel and never reads (paused socket) stays bounded;
//   - 24 connections at once: those above the server's 16 are refused (503);
//   - a witness client's time frames still advance after all of it.
//
//   node foxglove_hostile_test.mjs WS_URL NODE_MODULES
import { createRequire } from "node:module";
import { randomBytes } from "node:crypto";
import path from "node:path";

import { check, finish } from "../../lib/checks.mjs";

const [url, modules] = process.argv.slice(2);
const require = createRequire(path.join(modules, "noop.js"));
const WebSocket = require("ws");

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

// a raw client: every text message parsed, binary ones kept by opcode
function connect(protocols = ["foxglove.websocket.v1"]) {
  const ws = new WebSocket(url, protocols, { maxPayload: 64 << 20 });
  const c = { ws, texts: [], times: [], closed: null, refused: null };
  ws.on("message", (data, isBinary) => {
    if (!isBinary) return c.texts.push(JSON.parse(data.toString()));
    if (data[0] === 0x02) c.times.push(data.readBigUInt64LE(1));
  });
  ws.on("close", (code) => { c.closed = code; });
  c.open = new Promise((resolve) => {
    ws.on("open", () => resolve(true));
    ws.on("close", () => resolve(false));
    ws.on("unexpected-response", (req, res) => {
      c.refused = res.statusCode;
      req.destroy();
      resolve(false);
    });
    ws.on("error", () => resolve(false));
  });
  return c;
}
const statuses = (c) => c.texts.filter((m) => m.op === "status" && m.level === 2).map((m) => m.message);
async function waitFor(pred, ms = 5000) {
  for (let t = 0; t < ms && !pred(); t += 20) await sleep(20);
  return pred();
}

const witness = connect();
check(await witness.open, "the witness connects");
await waitFor(() => witness.times.length > 0);
const timeBefore = witness.times.at(-1);

// 1. garbage on one connection: an error status for each, and it stays open
const g = connect();
check(await g.open, "the garbage client connects");
await waitFor(() => g.texts.some((m) => m.op === "advertise"));
const advertised = g.texts.find((m) => m.op === "advertise")?.channels ?? [];
const garbage = [
  ["text", "}{ not json at all \u0000\u00ff"],
  ["binary", randomBytes(1000)],
  ["text", "[1, 2, 3]"],
  ["text", "[".repeat(20000) + "]".repeat(20000)],
  ["text", JSON.stringify({ op: "getParameters", parameterNames: [] })],
  ["text", JSON.stringify({ op: "subscribe", subscriptions: [{ id: 1, channelId: 9999 }, { id: 2, channelId: -1 }] })],
  ["text", JSON.stringify({ op: "subscribe", subscriptions: [{ id: 3, channelId: 4294967295 }] })],
  ["text", JSON.stringify({ op: "unsubscribe", subscriptionIds: [77] })],
  ["text", JSON.stringify({ op: "subscribe", subscriptions: [{ id: 5, channelId: advertised[0]?.id ?? 1 }] })],
  ["text", JSON.stringify({ op: "subscribe", subscriptions: [{ id: 5, channelId: advertised[1]?.id ?? 2 }] })],
];
for (const [kind, payload] of garbage) g.ws.send(payload, { binary: kind === "binary" });
const want = garbage.length - 2;  // the valid subscribe answers nothing; id -1 fails the whole request
check(await waitFor(() => statuses(g).length >= want),
      `garbage answered with ${statuses(g).length} error statuses (>= ${want}): ${JSON.stringify(statuses(g))}`);
check(statuses(g).some((s) => /unknown channel id 4294967295/.test(s)), "unknown channel id named");
check(statuses(g).some((s) => /subscription id 5 is in use/.test(s)), "duplicate subscription id named");
check(g.closed === null, `the garbage client is still connected (closed: ${g.closed})`);

// 2. a frame over the limit closes that connection with 1009 (message too big)
const huge = connect();
check(await huge.open, "the huge-frame client connects");
huge.ws.send(Buffer.alloc(1 << 20, 0x41));
check(await waitFor(() => huge.closed !== null), "the huge frame closes its connection");
// 1009 when the close frame beats the reset of the unread rest of the frame, else 1006
check(huge.closed === 1009 || huge.closed === 1006, `closed with 1009 or 1006 (got ${huge.closed})`);

// 3. a reader that never reads, subscribed to everything
const slow = connect();
check(await slow.open, "the slow client connects");
await waitFor(() => slow.texts.some((m) => m.op === "advertise"));
slow.ws.send(JSON.stringify({ op: "subscribe", subscriptions: advertised.map((c, i) => ({ id: i, channelId: c.id })) }));
await sleep(100);
slow.ws._socket.pause();

// 4. more connections than the server takes
const crowd = Array.from({ length: 24 }, () => connect());
await Promise.all(crowd.map((c) => c.open));
await waitFor(() => crowd.every((c) => c.refused !== null || c.ws.readyState === WebSocket.OPEN));
const turnedAway = crowd.filter((c) => c.refused === 503).length;
// 3 open (witness, garbage, slow): 13 more fit; one less if the huge client's close is not
// through on the server's side yet
check(turnedAway === 24 - 13 || turnedAway === 24 - 12,
      `${turnedAway} of 24 more connections refused with 503 (the server takes 16, 3 are open)`);
for (const c of crowd) c.ws.terminate();

// 5. the run went on: the witness's clock still advances
check(await waitFor(() => witness.times.length > 0 && witness.times.at(-1) > timeBefore, 10000),
      `time frames advance after the attack (${timeBefore} -> ${witness.times.at(-1)})`);
console.log(`garbage: ${statuses(g).length} error statuses; huge frame: closed ${huge.closed}; ` +
            `crowd: ${turnedAway} refused; witness: ${witness.times.length} time frames, ` +
            `sim time ${Number(timeBefore) / 1e9} -> ${Number(witness.times.at(-1)) / 1e9} s`);
slow.ws.terminate();
g.ws.close();
witness.ws.close();
finish();
