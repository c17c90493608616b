#!/usr/bin/env node
// SPDX-License-Identifier: MIT
// Reads an odomice MCAP export with an independent reader (@mcap/core) and
// prints what it found as one JSON object on stdout, for tst_mcap_interop to
// compare with `odomice track`'s CSV and the recording:
//   {"topics": {topic: {"count", "schema", "schemaEncoding", "messageEncoding",
//                       "last": <last message, parsed>, "lastLogTimeNs",
//                       "logTimesNs": [every message's log time, as strings]}},
//    "statistics": {...}, "chunks": N,
//    "chunkIndexes": {"compressions": [...], "compressedBytes", "uncompressedBytes"},
//    "windowed": {"topic", "count"}, "frames": {"total", "perDevice": [...]},
//    "health": {"perMouse": [{"statuses": {status: n}, "reasons": {status: reason},
//                             "maxSensorSpeedMps", "limitsMps": [distinct max_speed_mps]}],
//               "coasted": n, "corrected": n, "messages": n}}   (from /odomice/health)
// Chunks may be zstd-compressed: both readers decompress them with fzstd (an
// independent zstd decoder in plain JavaScript, no WebAssembly to fetch).
// It reads the file twice — McapIndexedReader (summary, chunk and message
// indexes, every CRC checked) and McapStreamReader (record by record) — plus
// one indexed read of one topic over the middle third of the run (chunk
// indexes by time, message indexes by channel), and fails (exit 1, reason on
// stderr) when the reads disagree, when the Statistics record's counts differ
// from the messages read, when log times of a channel go backwards, when a
// message's own timestamp is not its log time, or when a message is not
// valid JSON.
"use strict";
const fs = require("fs");
const { McapIndexedReader, McapStreamReader } = require("@mcap/core");
const fzstd = require("fzstd");

const decompressHandlers = {
  zstd: (buffer, decompressedSize) => {
    const out = fzstd.decompress(buffer, new Uint8Array(Number(decompressedSize)));
    if (out.length !== Number(decompressedSize))
      fail(`zstd chunk decompressed to ${out.length} bytes, its header says ${decompressedSize}`);
    return out;
  },
};

function fail(msg) {
  process.stderr.write(`read_mcap: ${msg}\n`);
  process.exit(1);
}

async function readIndexed(buf) {
  const readable = {
    size: async () => BigInt(buf.length),
    read: async (offset, size) => buf.subarray(Number(offset), Number(offset + size)),
  };
  const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
  const decoder = new TextDecoder("utf-8", { fatal: true });
  const topics = {};
  for (const [id, ch] of reader.channelsById) {
    const schema = reader.schemasById.get(ch.schemaId);
    topics[ch.topic] = {
      id,
      topic: ch.topic,
      count: 0,
      schema: schema ? schema.name : "",
      schemaEncoding: schema ? schema.encoding : "",
      messageEncoding: ch.messageEncoding,
      lastLogTimeNs: null,
      last: null,
      logTimesNs: [],
    };
  }
  const byId = new Map(Object.values(topics).map((t) => [t.id, t]));
  const frames = { total: 0, perDevice: [] };
  const health = { perMouse: [], coasted: 0, corrected: 0, messages: 0 };
  for await (const msg of reader.readMessages({ validateCrcs: true })) {
    const t = byId.get(msg.channelId);
    if (!t) fail(`message on unknown channel ${msg.channelId}`);
    if (t.lastLogTimeNs !== null && msg.logTime < BigInt(t.lastLogTimeNs))
      fail(`${t.topic}: log time goes backwards`);
    let parsed;
    try {
      parsed = JSON.parse(decoder.decode(msg.data));
    } catch (e) {
      fail(`channel ${msg.channelId} message ${msg.sequence}: not JSON: ${e.message}`);
    }
    // Every odomice message carries its time (the step's, or a frame batch's
    // last frame's), which is also its log time: a message index pointing at
    // the wrong message shows here.
    const stamp = parsed.timestamp;
    if (stamp && BigInt(stamp.sec) * 1000000000n + BigInt(stamp.nsec) !== msg.logTime)
      fail(`${t.topic} message ${msg.sequence}: timestamp is not its log time ${msg.logTime}`);
    t.count += 1;
    t.lastLogTimeNs = msg.logTime.toString();
    t.logTimesNs.push(t.lastLogTimeNs);
    t.last = parsed;
    if (t.schema === "odomice.MouseHealth") {
      health.messages += 1;
      if (parsed.coasted === true) health.coasted += 1;
      else if (parsed.coasted !== false) fail(`${t.topic} message ${msg.sequence}: coasted is not a boolean`);
      if (typeof parsed.corrected !== "boolean") fail(`${t.topic} message ${msg.sequence}: corrected is not a boolean`);
      if (parsed.corrected) health.corrected += 1;
      for (const m of parsed.mice) {
        while (health.perMouse.length <= m.index)
          health.perMouse.push({ statuses: {}, reasons: {}, maxSensorSpeedMps: 0, limitsMps: [] });
        const h = health.perMouse[m.index];
        h.statuses[m.status] = (h.statuses[m.status] ?? 0) + 1;
        if (typeof m.reason !== "string" || m.reason.length === 0)
          fail(`${t.topic} message ${msg.sequence}: mouse ${m.index} has no reason`);
        if ((h.reasons[m.status] ?? m.reason) !== m.reason)
          fail(`${t.topic}: status ${m.status} with two reasons`);
        h.reasons[m.status] = m.reason;
        h.maxSensorSpeedMps = Math.max(h.maxSensorSpeedMps, m.sensor_speed_mps);
        if (!h.limitsMps.includes(m.max_speed_mps)) h.limitsMps.push(m.max_speed_mps);
      }
    }
    if (t.schema === "odomice.RawFrames") {
      for (const f of parsed.frames) {
        if (f.kind !== "motion") continue;
        frames.total += 1;
        while (frames.perDevice.length <= f.device) frames.perDevice.push(0);
        frames.perDevice[f.device] += 1;
      }
    }
  }
  const s = reader.statistics;
  const statistics = s && {
    messageCount: Number(s.messageCount),
    channelCount: s.channelCount,
    schemaCount: s.schemaCount,
    chunkCount: s.chunkCount,
    messageStartTimeNs: s.messageStartTime.toString(),
    messageEndTimeNs: s.messageEndTime.toString(),
  };
  if (!s) fail("no Statistics record in the summary");
  for (const t of Object.values(topics)) {
    const n = Number(s.channelMessageCounts.get(t.id) ?? 0n);
    if (n !== t.count) fail(`Statistics says ${n} messages on channel ${t.id}, read ${t.count}`);
  }
  const chunkIndexes = {
    compressions: [...new Set(reader.chunkIndexes.map((c) => c.compression))],
    compressedBytes: reader.chunkIndexes.reduce((n, c) => n + Number(c.compressedSize), 0),
    uncompressedBytes: reader.chunkIndexes.reduce((n, c) => n + Number(c.uncompressedSize), 0),
  };
  const windowed = await readWindow(reader, topics, s);
  return { topics, statistics, chunks: reader.chunkIndexes.length, chunkIndexes, windowed, frames, health };
}

// One topic over the middle third of the run through the indexes: the same
// messages as the full read has in that range, and no other channel's.
async function readWindow(reader, topics, s) {
  const topic = "/odomice/pose";
  const t = topics[topic];
  if (!t) return null;
  const span = s.messageEndTime - s.messageStartTime;
  const startTime = s.messageStartTime + span / 3n;
  const endTime = s.messageStartTime + (2n * span) / 3n;
  const want = t.logTimesNs.filter((n) => BigInt(n) >= startTime && BigInt(n) <= endTime);
  const got = [];
  for await (const msg of reader.readMessages({ topics: [topic], startTime, endTime, validateCrcs: true })) {
    if (msg.channelId !== t.id) fail(`windowed read of ${topic}: a message on channel ${msg.channelId}`);
    got.push(msg.logTime.toString());
  }
  if (got.join() !== want.join())
    fail(`windowed read of ${topic}: ${got.length} messages, the full read has ${want.length} in the window`);
  return { topic, count: got.length };
}

function readStream(buf) {
  const reader = new McapStreamReader({ validateCrcs: true, decompressHandlers });
  reader.append(buf);
  const counts = new Map();
  let record;
  let footer = false;
  while ((record = reader.nextRecord())) {
    if (record.type === "Message") counts.set(record.channelId, (counts.get(record.channelId) ?? 0) + 1);
    if (record.type === "Footer") footer = true;
  }
  if (!reader.done()) fail("stream reader: file does not end where its records do");
  if (!footer) fail("stream reader: no Footer record");
  return counts;
}

(async () => {
  const path = process.argv[2];
  if (!path) fail("usage: read_mcap.js FILE.mcap");
  const buf = fs.readFileSync(path);
  const indexed = await readIndexed(buf);
  const streamed = readStream(buf);
  for (const [topic, t] of Object.entries(indexed.topics)) {
    const n = streamed.get(t.id) ?? 0;
    if (n !== t.count) fail(`${topic}: stream reader read ${n} messages, indexed reader ${t.count}`);
  }
  process.stdout.write(JSON.stringify(indexed) + "\n");
})().catch((e) => fail(e && e.stack ? e.stack : String(e)));
