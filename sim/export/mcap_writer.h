// McapWriter: a minimal writer of the MCAP container (the public specification, version 0):
// magic, Header, Schema and Channel records, Message records, DataEnd with the data section's
// CRC-32, a Summary section (schemas, channels, Statistics) and the Footer with the summary's
// CRC-32. No chunks or indexes: readers stream it. Little-endian, as the format is.
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace mocaman {

class McapWriter {
 public:
  McapWriter(const std::string& profile, const std::string& library);
  // JSON-schema schemas and JSON channels; ids start at 1.
  uint16_t addSchema(const std::string& name, const std::string& json_schema);
  uint16_t addChannel(uint16_t schema, const std::string& topic);
  void addMessage(uint16_t channel, uint64_t log_time_ns, const std::string& json);
  // The whole file (data section, summary, footer).
  std::string finish();

 private:
  struct Schema {
    uint16_t id;
    std::string name, data;
  };
  struct Channel {
    uint16_t id, schema;
    std::string topic;
  };
  std::string schemaRecord(const Schema& s) const;
  std::string channelRecord(const Channel& c) const;
  std::string data_;  // the data section so far (after the magic)
  std::vector<Schema> schemas_;
  std::vector<Channel> channels_;
  std::map<uint16_t, uint64_t> counts_;
  std::map<uint16_t, uint32_t> sequence_;
  uint64_t messages_ = 0, t_first_ = 0, t_last_ = 0;
  bool data_started_ = false;
};

// The CRC-32 (ISO-HDLC, as zlib's crc32) of `bytes`, from FFmpeg's libavutil.
uint32_t crc32(const std::string& bytes);

}  // namespace mocaman
