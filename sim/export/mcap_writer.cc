#include "sim/export/mcap_writer.h"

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
  kStatistics = 0x0B,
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
std::string record(uint8_t op, const std::string& body) {
  std::string r(1, static_cast<char>(op));
  put<uint64_t>(r, body.size());
  return r + body;
}

}  // namespace

uint32_t crc32(const std::string& bytes) {
  const AVCRC* table = av_crc_get_table(AV_CRC_32_IEEE_LE);
  return av_crc(table, 0xffffffffu, reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()) ^ 0xffffffffu;
}

McapWriter::McapWriter(const std::string& profile, const std::string& library) {
  std::string body;
  putString(body, profile);
  putString(body, library);
  data_ = record(kHeader, body);
}

uint16_t McapWriter::addSchema(const std::string& name, const std::string& json_schema) {
  const Schema s{static_cast<uint16_t>(schemas_.size() + 1), name, json_schema};
  schemas_.push_back(s);
  data_ += schemaRecord(s);
  return s.id;
}

uint16_t McapWriter::addChannel(uint16_t schema, const std::string& topic) {
  const Channel c{static_cast<uint16_t>(channels_.size() + 1), schema, topic};
  channels_.push_back(c);
  data_ += channelRecord(c);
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
  data_ += record(kMessage, body);
  ++counts_[channel];
  if (messages_++ == 0) t_first_ = t_ns;
  t_first_ = std::min(t_first_, t_ns);
  t_last_ = std::max(t_last_, t_ns);
}

std::string McapWriter::finish() {
  std::string file(kMagic, 8);
  file += data_;
  std::string data_end;
  put<uint32_t>(data_end, crc32(file));  // every byte before the DataEnd record
  file += record(kDataEnd, data_end);

  const uint64_t summary_start = file.size();
  std::string summary;
  for (const Schema& s : schemas_) summary += schemaRecord(s);
  for (const Channel& c : channels_) summary += channelRecord(c);
  std::string stats;
  put<uint64_t>(stats, messages_);
  put<uint16_t>(stats, static_cast<uint16_t>(schemas_.size()));
  put<uint32_t>(stats, static_cast<uint32_t>(channels_.size()));
  put<uint32_t>(stats, 0);  // attachments
  put<uint32_t>(stats, 0);  // metadata
  put<uint32_t>(stats, 0);  // chunks
  put<uint64_t>(stats, t_first_);
  put<uint64_t>(stats, t_last_);
  std::string counts;
  for (const auto& [channel, n] : counts_) {
    put<uint16_t>(counts, channel);
    put<uint64_t>(counts, n);
  }
  put<uint32_t>(stats, static_cast<uint32_t>(counts.size()));
  stats += counts;
  summary += record(kStatistics, stats);
  file += summary;
  // Footer: summary start, no summary-offset section, then the CRC of the summary and the
  // footer's fields before it.
  std::string footer_fields;
  put<uint64_t>(footer_fields, summary_start);
  put<uint64_t>(footer_fields, 0);
  std::string footer_head(1, static_cast<char>(kFooter));
  put<uint64_t>(footer_head, 8 + 8 + 4);
  const uint32_t summary_crc = crc32(summary + footer_head + footer_fields);
  file += footer_head + footer_fields;
  put<uint32_t>(file, summary_crc);
  file.append(kMagic, 8);
  return file;
}

}  // namespace mocaman
