#!/usr/bin/env node
// Reads an odomice MCAP export with an independent reader (@mcap/core) and
// prints what it found as one JSON object on stdout, for tst_mcap_interop to
// compare with `odomice track`'s CSV and the recording:
//   {"topics": {topic: {"count", "schema", "schemaEncoding", "messageEncoding",
//                       "last": <last message, parsed>, "lastLogTimeNs"}},
//    "statistics": {...}, "chunks": N, "frames": {"total", "perDevice": [...]}}
// It reads the file twice — McapIndexedReader (summary, chunk and message
// indexes, every CRC checked) and McapStreamReader (record by record) — and
// fails (exit 1, reason on stderr) when the two disagree, when the Statistics
// record's counts differ from the messages read, when log times of a channel
// go backwards, or when a message is not valid JSON.
"use strict";
const fs = require("fs");
const { McapIndexedReader, McapStreamReader } = require("@mcap/core");

function fail(msg) {
  process.stderr.write(`read_mcap: ${msg}\n`);
  process.exit(1);
}

async function readIndexed(buf) {
  const readable = {
    size: async () => BigInt(buf.length),
    read: async (offset, size) => buf.subarray(Number(offset), Number(offset + size)),
  };
  const reader = await McapIndexedReader.Initialize({ readable });
  const decoder = new TextDecoder("utf-8", { fatal: true });
  const topics = {};
  for (const [id, ch] of reader.channelsById) {
    const schema = reader.schemasById.get(ch.schemaId);
    topics[ch.topic] = {
      id,
      count: 0,
      schema: schema ? schema.name : "",
      schemaEncoding: schema ? schema.encoding : "",
      messageEncoding: ch.messageEncoding,
      lastLogTimeNs: null,
      last: null,
    };
  }
  const byId = new Map(Object.values(topics).map((t) => [t.id, t]));
  const frames = { total: 0, perDevice: [] };
  for await (const msg of reader.readMessages({ validateCrcs: true })) {
    const t = byId.get(msg.channelId);
    if (!t) fail(`message on unknown channel ${msg.channelId}`);
    if (t.lastLogTimeNs !== null && msg.logTime < BigInt(t.lastLogTimeNs))
      fail(`${t.topicName}: log time goes backwards`);
    let parsed;
    try {
      parsed = JSON.parse(decoder.decode(msg.data));
    } catch (e) {
      fail(`channel ${msg.channelId} message ${msg.sequence}: not JSON: ${e.message}`);
    }
    t.count += 1;
    t.lastLogTimeNs = msg.logTime.toString();
    t.last = parsed;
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
  return { topics, statistics, chunks: reader.chunkIndexes.length, frames };
}

function readStream(buf) {
  const reader = new McapStreamReader({ validateCrcs: true });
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
