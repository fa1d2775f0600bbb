#include "sim/export/mcap_writer.h"

#include <zstd.h>

#include <algorithm>
#include <stdexcept>

extern "C" {
#include <libavutil/crc.h>
}

namespace mocaman {
namespace {

const char kMagic[] = "\x89MCAP0\r\n";  // 8 bytes

enum Op : uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

template <class T>
void put(std::string& out, T v) {
  for (size_t i = 0; i < sizeof(T); ++i) out.push_back(static_cast<char>((static_cast<uint64_t>(v) >> (8 * i)) & 0xff));
}
void putString(std::string& out, const std::string& s) {
  put<uint32_t>(out, static_cast<uint32_t>(s.size()));
  out += s;
}
void putBytes64(std::string& out, const std::string& s) {
  put<uint64_t>(out, s.size());
  out += s;
}
std::string record(uint8_t op, const std::string& body) {
  std::string r(1, static_cast<char>(op));
  put<uint64_t>(r, body.size());
  return r + body;
}

std::string zstd(const std::string& raw) {
  std::string out(ZSTD_compressBound(raw.size()), '\0');
  const size_t n = ZSTD_compress(out.data(), out.size(), raw.data(), raw.size(), 3);
  if (ZSTD_isError(n)) throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(n));
  out.resize(n);
  return out;
}

}  // namespace

uint32_t crc32(const std::string& bytes) {
  const AVCRC* table = av_crc_get_table(AV_CRC_32_IEEE_LE);
  return av_crc(table, 0xffffffffu, reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()) ^ 0xffffffffu;
}

McapWriter::McapWriter(const std::string& profile, const std::string& library, size_t chunk_bytes)
    : chunk_bytes_(chunk_bytes), file_(kMagic, 8) {
  std::string body;
  putString(body, profile);
  putString(body, library);
  file_ += record(kHeader, body);
}

uint16_t McapWriter::addSchema(const std::string& name, const std::string& json_schema) {
  const Schema s{static_cast<uint16_t>(schemas_.size() + 1), name, json_schema};
  schemas_.push_back(s);
  chunk_.records += schemaRecord(s);
  return s.id;
}

uint16_t McapWriter::addChannel(uint16_t schema, const std::string& topic) {
  const Channel c{static_cast<uint16_t>(channels_.size() + 1), schema, topic};
  channels_.push_back(c);
  chunk_.records += channelRecord(c);
  return c.id;
}

std::string McapWriter::schemaRecord(const Schema& s) const {
  std::string body;
  put<uint16_t>(body, s.id);
  putString(body, s.name);
  putString(body, "jsonschema");
  putString(body, s.data);  // bytes with a uint32 length
  return record(kSchema, body);
}

std::string McapWriter::channelRecord(const Channel& c) const {
  std::string body;
  put<uint16_t>(body, c.id);
  put<uint16_t>(body, c.schema);
  putString(body, c.topic);
  putString(body, "json");
  put<uint32_t>(body, 0);  // metadata: an empty map (its byte length)
  return record(kChannel, body);
}

void McapWriter::addMessage(uint16_t channel, uint64_t t_ns, const std::string& json) {
  std::string body;
  put<uint16_t>(body, channel);
  put<uint32_t>(body, sequence_[channel]++);
  put<uint64_t>(body, t_ns);  // log time
  put<uint64_t>(body, t_ns);  // publish time
  body += json;
  chunk_.index[channel].emplace_back(t_ns, chunk_.records.size());
  chunk_.records += record(kMessage, body);
  chunk_.t_first = std::min(chunk_.t_first, t_ns);
  chunk_.t_last = std::max(chunk_.t_last, t_ns);
  ++counts_[channel];
  t_first_ = messages_++ == 0 ? t_ns : std::min(t_first_, t_ns);
  t_last_ = std::max(t_last_, t_ns);
  if (chunk_.records.size() >= chunk_bytes_) closeChunk();
}

// The open chunk, compressed, then its message indexes; its Chunk Index for the summary.
void McapWriter::closeChunk() {
  if (chunk_.records.empty()) return;
  const uint64_t t0 = chunk_.index.empty() ? 0 : chunk_.t_first, t1 = chunk_.index.empty() ? 0 : chunk_.t_last;
  const std::string packed = zstd(chunk_.records);
  std::string body;
  put<uint64_t>(body, t0);
  put<uint64_t>(body, t1);
  put<uint64_t>(body, chunk_.records.size());
  put<uint32_t>(body, crc32(chunk_.records));
  putString(body, "zstd");
  putBytes64(body, packed);
  const uint64_t chunk_start = file_.size();
  file_ += record(kChunk, body);
  const uint64_t chunk_length = file_.size() - chunk_start;
  std::string offsets;
  const uint64_t indexes_start = file_.size();
  for (const auto& [channel, entries] : chunk_.index) {
    put<uint16_t>(offsets, channel);
    put<uint64_t>(offsets, file_.size());
    std::string idx, pairs;
    put<uint16_t>(idx, channel);
    for (const auto& [t, off] : entries) {
      put<uint64_t>(pairs, t);
      put<uint64_t>(pairs, off);
    }
    putString(idx, pairs);
    file_ += record(kMessageIndex, idx);
  }
  std::string ci;
  put<uint64_t>(ci, t0);
  put<uint64_t>(ci, t1);
  put<uint64_t>(ci, chunk_start);
  put<uint64_t>(ci, chunk_length);
  putString(ci, offsets);
  put<uint64_t>(ci, file_.size() - indexes_start);
  putString(ci, "zstd");
  put<uint64_t>(ci, packed.size());
  put<uint64_t>(ci, chunk_.records.size());
  chunk_indexes_.push_back(record(kChunkIndex, ci));
  chunk_ = OpenChunk{};
}

void McapWriter::addAttachment(const std::string& name, const std::string& media_type, const std::string& data) {
  std::string body;
  put<uint64_t>(body, 0);  // log time
  put<uint64_t>(body, 0);  // create time
  putString(body, name);
  putString(body, media_type);
  putBytes64(body, data);
  put<uint32_t>(body, crc32(body));
  const uint64_t at = file_.size();
  file_ += record(kAttachment, body);
  std::string idx;
  put<uint64_t>(idx, at);
  put<uint64_t>(idx, file_.size() - at);
  put<uint64_t>(idx, 0);
  put<uint64_t>(idx, 0);
  put<uint64_t>(idx, data.size());
  putString(idx, name);
  putString(idx, media_type);
  attachment_indexes_.push_back(record(kAttachmentIndex, idx));
}

void McapWriter::addMetadata(const std::string& name, const std::map<std::string, std::string>& values) {
  std::string body, map;
  putString(body, name);
  for (const auto& [k, v] : values) {
    putString(map, k);
    putString(map, v);
  }
  putString(body, map);
  const uint64_t at = file_.size();
  file_ += record(kMetadata, body);
  std::string idx;
  put<uint64_t>(idx, at);
  put<uint64_t>(idx, file_.size() - at);
  putString(idx, name);
  metadata_indexes_.push_back(record(kMetadataIndex, idx));
}

// The summary's groups (one opcode each) and, in `offsets`, a Summary Offset record for each.
std::string McapWriter::summaryGroups(uint64_t summary_start, std::string& offsets) const {
  std::string stats;
  put<uint64_t>(stats, messages_);
  put<uint16_t>(stats, static_cast<uint16_t>(schemas_.size()));
  put<uint32_t>(stats, static_cast<uint32_t>(channels_.size()));
  put<uint32_t>(stats, static_cast<uint32_t>(attachment_indexes_.size()));
  put<uint32_t>(stats, static_cast<uint32_t>(metadata_indexes_.size()));
  put<uint32_t>(stats, static_cast<uint32_t>(chunk_indexes_.size()));
  put<uint64_t>(stats, t_first_);
  put<uint64_t>(stats, t_last_);
  std::string counts;
  for (const auto& [channel, n] : counts_) {
    put<uint16_t>(counts, channel);
    put<uint64_t>(counts, n);
  }
  putString(stats, counts);
  std::vector<std::pair<uint8_t, std::string>> groups(6);
  groups[0].first = kSchema;
  for (const Schema& s : schemas_) groups[0].second += schemaRecord(s);
  groups[1].first = kChannel;
  for (const Channel& c : channels_) groups[1].second += channelRecord(c);
  groups[2] = {kStatistics, record(kStatistics, stats)};
  groups[3].first = kChunkIndex;
  for (const std::string& r : chunk_indexes_) groups[3].second += r;
  groups[4].first = kAttachmentIndex;
  for (const std::string& r : attachment_indexes_) groups[4].second += r;
  groups[5].first = kMetadataIndex;
  for (const std::string& r : metadata_indexes_) groups[5].second += r;
  std::string summary;
  for (const auto& [op, bytes] : groups) {
    if (bytes.empty()) continue;
    std::string so;
    put<uint8_t>(so, op);
    put<uint64_t>(so, summary_start + summary.size());
    put<uint64_t>(so, bytes.size());
    offsets += record(kSummaryOffset, so);
    summary += bytes;
  }
  return summary;
}

std::string McapWriter::finish() {
  closeChunk();
  std::string file = std::move(file_);
  std::string data_end;
  put<uint32_t>(data_end, crc32(file));  // every byte before the DataEnd record
  file += record(kDataEnd, data_end);

  const uint64_t summary_start = file.size();
  std::string offsets;
  const std::string summary = summaryGroups(summary_start, offsets);
  const uint64_t offsets_start = summary_start + summary.size();
  // Footer: summary start, summary-offset start, then the CRC of the summary, the offsets and the
  // footer's fields before it.
  std::string footer_fields;
  put<uint64_t>(footer_fields, summary_start);
  put<uint64_t>(footer_fields, offsets_start);
  std::string footer_head(1, static_cast<char>(kFooter));
  put<uint64_t>(footer_head, 8 + 8 + 4);
  const uint32_t summary_crc = crc32(summary + offsets + footer_head + footer_fields);
  file += summary + offsets + footer_head + footer_fields;
  put<uint32_t>(file, summary_crc);
  file.append(kMagic, 8);
  return file;
}

}  // namespace mocaman
