#!/usr/bin/env node
// SPDX-License-Identifier: MIT
// An independent Foxglove WebSocket client for odomice's remote-stream
// tests: @foxglove/ws-protocol's FoxgloveClient over the `ws` package.
//
//   node client.js URL [--subscribe TOPIC,TOPIC...] [--abuse] [--timeout-s S]
//                      [--out FILE] [--done-after-motion N --done-file F [--done-poses K]]
//                      [--log]
//
// Connects, subscribes to the named topics once they are advertised, and
// collects every message until the server closes the connection (or the
// timeout). With --abuse it first sends what a subscribe-only server must
// refuse (malformed, oversized, unknown, publish attempts) and records the
// status replies. Writes one JSON summary to FILE (or stdout):
//   {"serverInfo", "channels", "status":[...], "counts":{topic:n},
//    "last":{topic:message}, "first":{topic:message}, "log_time_ordered":{topic:bool},
//    "last_log_time_ns":{topic:"n"}, "closed":bool, "timed_out":bool,
//    "frames":{port:{"motion","dropped","sum_dx","sum_dy"}},   (from /odomice/frames)
//    "health":{"statuses":{index:{status:n}}, "reasons":{status:reason},
//              "max_speed_mps":{index:[distinct]}, "max_sensor_speed_mps":{index:v},
//              "coasted":n, "coasted_missing":n (coasted or corrected not a boolean)}}
//                                                               (from /odomice/health)
// --done-file F is created once N motion frames (all devices) have arrived
// and then K (default 30) more /odomice/pose messages: the steps holding the
// last frames have closed (a live server closes them 200 ms after the mice
// went still). A test script waits for it instead of guessing how long a
// cold machine takes. With K = 0 it is created on the Nth motion frame
// itself (a test of the server's stop path: SIGTERM while steps are open).
// --log adds, in arrival order, "frame_log": [[t_us, device, kind, dx, dy]]
// of every /odomice/frames entry, "devices" (the last frames message's list)
// and "pose_log": [[sec, nsec, x, y, qz, qw]] of every /odomice/pose: what
// a test needs to rerun the estimator on exactly the frames the server had.
"use strict";

const fs = require("fs");
const WebSocket = require("ws");
const { FoxgloveClient } = require("@foxglove/ws-protocol");

const args = process.argv.slice(2);
const url = args[0];
let topics = [];
let abuse = false;
let timeoutS = 60;
let out = null;
let doneAfterMotion = 0;
let doneFile = null;
let motionSeen = 0;
let posesAfterMotion = 0;
let donePoses = 30;
let log = false;
for (let i = 1; i < args.length; ++i) {
  if (args[i] === "--subscribe") topics = args[++i].split(",").filter((t) => t.length > 0);
  else if (args[i] === "--abuse") abuse = true;
  else if (args[i] === "--timeout-s") timeoutS = Number(args[++i]);
  else if (args[i] === "--out") out = args[++i];
  else if (args[i] === "--done-after-motion") doneAfterMotion = Number(args[++i]);
  else if (args[i] === "--done-file") doneFile = args[++i];
  else if (args[i] === "--done-poses") donePoses = Number(args[++i]);
  else if (args[i] === "--log") log = true;
  else {
    process.stderr.write(`client.js: unknown argument ${args[i]}\n`);
    process.exit(2);
  }
}

const summary = {
  serverInfo: null,
  channels: [],
  status: [],
  counts: {},
  first: {},
  last: {},
  log_time_ordered: {},
  last_log_time_ns: {},
  errors: [],
  frames: {},
  health: { statuses: {}, reasons: {}, max_speed_mps: {}, max_sensor_speed_mps: {}, coasted: 0, coasted_missing: 0 },
  closed: false,
  timed_out: false,
};
if (log) {
  summary.frame_log = [];
  summary.devices = [];
  summary.pose_log = [];
}
let doneWritten = false;
function maybeDone() {
  if (doneWritten || doneFile === null || doneAfterMotion <= 0) return;
  if (motionSeen < doneAfterMotion || posesAfterMotion < donePoses) return;
  doneWritten = true;
  fs.writeFileSync(doneFile, `${motionSeen}\n`);
}
const decoder = new TextDecoder();
const subscriptionTopic = new Map();
let finished = false;

function finish(code) {
  if (finished) return;
  finished = true;
  const text = JSON.stringify(summary);
  if (out) fs.writeFileSync(out, text);
  else process.stdout.write(text + "\n");
  process.exit(code);
}

const ws = new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
const client = new FoxgloveClient({ ws });

function sendAbuse() {
  // Each must be answered with a status message and change nothing.
  ws.send("this is not json");
  ws.send("[1,2,3]");
  ws.send(JSON.stringify({ op: "subscribe" }));
  ws.send(JSON.stringify({ op: "subscribe", subscriptions: [{ id: -1, channelId: 1 }] }));
  ws.send(JSON.stringify({ op: "noSuchOp" }));
  ws.send(JSON.stringify({ op: "subscribe", subscriptions: [{ id: 900, channelId: 12345 }] }));
  ws.send(JSON.stringify({ op: "unsubscribe", subscriptionIds: [777] }));
  ws.send(JSON.stringify({ op: "subscribe", pad: "x".repeat(70 * 1024) }));  // over 64 KiB
  client.advertise({ topic: "/evil", encoding: "json", schemaName: "evil" });
  client.sendMessage(1, new TextEncoder().encode('{"x":1}'));  // binary 0x01: publish attempt
  ws.send(JSON.stringify({ op: "setParameters", parameters: [{ name: "a", value: 1 }] }));
}

client.on("serverInfo", (info) => {
  summary.serverInfo = info;
});
client.on("status", (status) => {
  summary.status.push(status);
});
client.on("error", (error) => {
  summary.errors.push(String(error && error.message ? error.message : error));
});
client.on("advertise", (channels) => {
  summary.channels.push(...channels);
  if (abuse) sendAbuse();
  for (const channel of channels) {
    if (!topics.includes(channel.topic)) continue;
    const id = client.subscribe(channel.id);
    subscriptionTopic.set(id, channel.topic);
    summary.counts[channel.topic] = 0;
    summary.log_time_ordered[channel.topic] = true;
  }
});
client.on("message", ({ subscriptionId, timestamp, data }) => {
  const topic = subscriptionTopic.get(subscriptionId);
  if (topic === undefined) {
    summary.errors.push(`message for unknown subscription ${subscriptionId}`);
    return;
  }
  const message = JSON.parse(decoder.decode(data));
  if (summary.counts[topic] === 0) summary.first[topic] = message;
  if (topic === "/odomice/pose" && doneFile !== null && doneAfterMotion > 0 && motionSeen >= doneAfterMotion) {
    posesAfterMotion += 1;
    maybeDone();
  }
  if (log && topic === "/odomice/pose") {
    const p = message.pose;
    summary.pose_log.push([message.timestamp.sec, message.timestamp.nsec, p.position.x, p.position.y,
                           p.orientation.z, p.orientation.w]);
  }
  summary.counts[topic] += 1;
  summary.last[topic] = message;
  if (topic === "/odomice/health") {
    const h = summary.health;
    if (message.coasted === true) h.coasted += 1;
    else if (message.coasted !== false) h.coasted_missing += 1;
    if (typeof message.corrected !== "boolean") h.coasted_missing += 1;
    for (const m of message.mice) {
      const st = (h.statuses[m.index] ??= {});
      st[m.status] = (st[m.status] ?? 0) + 1;
      h.reasons[m.status] = m.reason;
      const limits = (h.max_speed_mps[m.index] ??= []);
      if (!limits.includes(m.max_speed_mps)) limits.push(m.max_speed_mps);
      h.max_sensor_speed_mps[m.index] = Math.max(h.max_sensor_speed_mps[m.index] ?? 0, m.sensor_speed_mps);
    }
  }
  if (topic === "/odomice/frames") {
    // What a remote estimator would consume: raw counts per device port.
    if (log) summary.devices = message.devices;
    for (const f of message.frames) {
      if (log) summary.frame_log.push([f.t_us, f.device, f.kind, f.dx, f.dy]);
      const port = message.devices[f.device].port;
      const d = (summary.frames[port] ??= { motion: 0, dropped: 0, sum_dx: 0, sum_dy: 0 });
      if (f.kind === "motion") {
        d.motion += 1;
        motionSeen += 1;
        maybeDone();
        d.sum_dx += f.dx;
        d.sum_dy += f.dy;
      } else if (f.kind === "dropped") {
        d.dropped += 1;
      }
    }
  }
  const previous = summary.last_log_time_ns[topic];
  if (previous !== undefined && BigInt(previous) > timestamp) summary.log_time_ordered[topic] = false;
  summary.last_log_time_ns[topic] = timestamp.toString();
});
client.on("close", () => {
  summary.closed = true;
  finish(0);
});

setTimeout(() => {
  summary.timed_out = true;
  finish(3);
}, timeoutS * 1000);
