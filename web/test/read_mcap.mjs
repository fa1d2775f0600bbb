// Reads an exported MCAP file with an independent reader (@mcap/core, CRCs validated) and checks
// it against the run's trajectory.csv: one message per row on each trajectory topic, the events,
// and the values of the first and last rows.  usage: node read_mcap.mjs FILE.mcap RUN_DIR
import { readFileSync } from "node:fs";
import { crc32 } from "node:zlib";
import { McapStreamReader } from "@mcap/core";

const [file, run] = process.argv.slice(2);
const fail = (msg) => {
  console.error("read_mcap: " + msg);
  process.exit(1);
};
const lines = readFileSync(run + "/trajectory.csv", "utf8").trim().split("\n");
const header = lines[0].split(",");
const rows = lines.slice(1).map((l) => l.split(",").map(Number));
const col = (name) => header.indexOf(name);
const events = readFileSync(run + "/events.csv", "utf8").trim().split("\n").length - 1;

const bytes = readFileSync(file);
// The CRCs, checked with zlib's CRC-32 (the stream reader checks chunk CRCs only): the footer's
// summary_start locates the DataEnd record just before the summary.
const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
const footerAt = bytes.length - 8 - 29;
if (bytes[footerAt] !== 0x02) fail("no footer record before the closing magic");
const summaryStart = Number(view.getBigUint64(footerAt + 9, true));
if (bytes[summaryStart - 13] !== 0x0f) fail("no DataEnd record before the summary");
if (view.getUint32(summaryStart - 4, true) !== crc32(bytes.subarray(0, summaryStart - 13)))
  fail("data section CRC mismatch");
if (view.getUint32(bytes.length - 12, true) !== crc32(bytes.subarray(summaryStart, bytes.length - 12)))
  fail("summary CRC mismatch");
const reader = new McapStreamReader({ validateCrcs: true });
reader.append(bytes);
const channels = new Map(), counts = new Map(), firstLast = new Map();
let footer = false, dataEnd = false, stats = null;
for (let r; (r = reader.nextRecord()); ) {
  if (r.type === "Channel") channels.set(r.id, r.topic);
  if (r.type === "DataEnd") dataEnd = true;
  if (r.type === "Statistics") stats = r;
  if (r.type === "Footer") footer = true;
  if (r.type !== "Message") continue;
  const topic = channels.get(r.channelId);
  counts.set(topic, (counts.get(topic) ?? 0) + 1);
  const msg = JSON.parse(new TextDecoder().decode(r.data));
  if (!firstLast.has(topic)) firstLast.set(topic, { first: msg, last: msg, ns: r.logTime });
  firstLast.get(topic).last = msg;
}
if (!reader.done() || !footer || !dataEnd) fail("the file did not end with DataEnd, summary and footer");
const topics = ["/robot/state", "/robot/setpoint", "/human/wrench", "/sensor/ft", "/robot/command", "/robot/modes",
                "/worker/state"];
for (const t of topics)
  if (counts.get(t) !== rows.length) fail(`${t}: ${counts.get(t)} messages for ${rows.length} rows`);
if (counts.get("/events") !== events) fail(`/events: ${counts.get("/events")} messages for ${events} lines`);
if (Number(stats.messageCount) !== topics.length * rows.length + events) fail("Statistics: wrong message count");
const close = (a, b) => Math.abs(a - b) <= 1e-9 * Math.max(1, Math.abs(b));
const state = firstLast.get("/robot/state"), last = rows[rows.length - 1];
if (!close(state.last.base[0], last[col("base_x_m")]) || !close(state.last.q[3], last[col("q4_rad")]) ||
    !close(state.first.tcp_p[2], rows[0][col("tcp_z_m")]))
  fail("/robot/state values differ from trajectory.csv");
const cmd = firstLast.get("/robot/command");
if (!close(cmd.last.tau[1], last[col("tau2_Nm")])) fail("/robot/command values differ");
if (firstLast.get("/robot/modes").last.admittance_on !== last[col("admittance_on")]) fail("/robot/modes differ");
if (!close(firstLast.get("/worker/state").last.mannequin_elbow_flex_rad, last[col("mannequin_elbow_flex_rad")]))
  fail("/worker/state differs");
console.log(`ok: ${rows.length} rows x ${topics.length} topics + ${events} events, CRCs valid`);
