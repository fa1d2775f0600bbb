// McapWriter: a writer of the MCAP container (the public specification, version 0) laid out for
// indexed readers: magic, Header; Schema, Channel and Message records in zstd-compressed Chunks,
// each followed by one Message Index per channel; Attachments and Metadata; DataEnd with the data
// section's CRC-32; a Summary section (schemas, channels, Statistics, Chunk, Attachment and
// Metadata Indexes) with its Summary Offsets; the Footer with the summary's CRC-32. Little-endian,
// as the format is. The file is built in memory (runs are tens of MB at most).
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace mocaman {

class McapWriter {
 public:
  // chunk_bytes: a chunk is closed once its uncompressed records reach this size.
  McapWriter(const std::string& profile, const std::string& library, size_t chunk_bytes = 1 << 20);
  // JSON-schema schemas and JSON channels; ids start at 1.
  uint16_t addSchema(const std::string& name, const std::string& json_schema);
  uint16_t addChannel(uint16_t schema, const std::string& topic);
  // Messages must come in non-decreasing log time per channel (readers' order within a chunk).
  void addMessage(uint16_t channel, uint64_t log_time_ns, const std::string& json);
  void addAttachment(const std::string& name, const std::string& media_type, const std::string& data);
  void addMetadata(const std::string& name, const std::map<std::string, std::string>& values);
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
  struct OpenChunk {
    std::string records;
    std::map<uint16_t, std::vector<std::pair<uint64_t, uint64_t>>> index;  // channel -> (time, offset)
    uint64_t t_first = UINT64_MAX, t_last = 0;
  };
  std::string schemaRecord(const Schema& s) const;
  std::string channelRecord(const Channel& c) const;
  void closeChunk();
  std::string summaryGroups(uint64_t summary_start, std::string& offsets) const;

  size_t chunk_bytes_;
  std::string file_;  // magic, header and every closed chunk, attachment and metadata so far
  OpenChunk chunk_;
  std::vector<Schema> schemas_;
  std::vector<Channel> channels_;
  std::vector<std::string> chunk_indexes_, attachment_indexes_, metadata_indexes_;  // summary records
  std::map<uint16_t, uint64_t> counts_;
  std::map<uint16_t, uint32_t> sequence_;
  uint64_t messages_ = 0, t_first_ = 0, t_last_ = 0;
};

// The CRC-32 (ISO-HDLC, as zlib's crc32) of `bytes`, from FFmpeg's libavutil.
uint32_t crc32(const std::string& bytes);

}  // namespace mocaman
