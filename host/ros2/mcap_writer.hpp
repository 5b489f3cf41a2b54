// Writes an MCAP file (ros2/mcap_format) to a stream as messages come:
// messages gathered into zstd-compressed chunks, each followed by its
// message indexes; at the end the summary (schemas, channels, statistics,
// chunk indexes), its CRC and the data section's, so that a viewer seeks
// straight to any time.
#pragma once

#include <cstdint>
#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace esoc::ros2 {

class McapWriter {
 public:
  // Writes the magic and the Header record (`profile`, e.g. "ros2").
  McapWriter(std::ostream& out, const std::string& profile, std::size_t chunk_bytes = 1 << 20);

  // The schema's id (from 1): `encoding` "ros2msg" for a ROS 2 .msg text.
  std::uint16_t add_schema(const std::string& name, const std::string& encoding, const std::string& data);
  // The channel's id (from 0).
  std::uint16_t add_channel(const std::string& topic, const std::string& message_encoding, std::uint16_t schema);
  void add_message(std::uint16_t channel, std::uint64_t log_time_ns, const std::vector<std::uint8_t>& data);
  // The last chunk, the summary and the footer. Nothing may be added after.
  void finish();

 private:
  struct Index {  // a chunk's, in the summary
    std::uint64_t start_time, end_time, offset, length;
    std::map<std::uint16_t, std::uint64_t> message_index_offsets;
    std::uint64_t message_index_length, compressed, uncompressed;
  };
  void emit(const std::vector<std::uint8_t>& record);  // to the file, counted into the data CRC
  void flush_chunk();

  std::ostream& out_;
  std::size_t chunk_bytes_;
  std::uint64_t written_ = 0;
  std::uint32_t crc_ = 0;
  std::vector<std::vector<std::uint8_t>> schemas_, channels_;  // their records, repeated in the summary
  std::vector<std::uint8_t> chunk_;  // the open chunk's records
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_messages_;  // time, offset
  std::uint64_t chunk_start_ = 0, chunk_end_ = 0;
  std::vector<Index> indexes_;
  std::map<std::uint16_t, std::uint64_t> counts_;
  std::uint64_t messages_ = 0, first_time_ = 0, last_time_ = 0;
  std::uint32_t sequence_ = 0;
};

}  // namespace esoc::ros2
