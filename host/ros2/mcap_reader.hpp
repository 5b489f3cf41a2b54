// Reads an MCAP file's channels and messages (ros2/mcap_format), checking
// every length against the bytes that hold it before it is used, and every
// CRC a writer set: each chunk's, the summary's and the data section's.
// With a summary, the channels come from it and chunks without a wanted
// channel (its chunk index says) are not decompressed; without one (a
// recording cut short), one linear read at opening finds them. Chunks are
// zstd, lz4 (frame format) or uncompressed. A malformed file is an error
// naming it, the byte and what was expected.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace esoc::ros2 {

struct McapChannel {
  std::uint16_t id = 0;
  std::string topic, message_encoding;
  std::string schema_name, schema_encoding;  // empty: no schema
};

struct RawMessage {
  std::uint16_t channel = 0;
  std::uint64_t log_time = 0;  // ns
  const std::uint8_t* data = nullptr;  // valid until the next call
  std::size_t size = 0;
};

class McapReader {
 public:
  explicit McapReader(const std::string& path);
  // The bytes of an MCAP file in memory (the caller's, outliving the
  // reader), named `name` in errors: for the fuzzer.
  McapReader(std::string name, const std::uint8_t* data, std::size_t size);
  ~McapReader();
  McapReader(const McapReader&) = delete;
  McapReader& operator=(const McapReader&) = delete;

  const std::string& path() const { return path_; }
  const std::map<std::uint16_t, McapChannel>& channels() const { return channels_; }
  bool has_summary() const { return summary_; }

  // From the first message again, yielding those of `wanted` channels only.
  void start(const std::set<std::uint16_t>& wanted);
  bool next(RawMessage& message);

 private:
  void open();
  void open_summary(std::uint64_t summary_start);
  void scan_linear();
  void check_data_crc();
  bool step(RawMessage* message, bool collect);
  void load_chunk(std::uint64_t at, const std::uint8_t* body, std::uint64_t length);
  void add_schema(std::uint64_t at, const std::uint8_t* body, std::uint64_t length);
  void add_channel(std::uint64_t at, const std::uint8_t* body, std::uint64_t length);
  [[noreturn]] void fail(std::uint64_t at, const std::string& what) const;

  std::string path_;
  const std::uint8_t* file_ = nullptr;
  std::size_t size_ = 0;
  bool mapped_ = false;  // file_ is this reader's mapping
  bool summary_ = false;
  std::uint64_t data_end_ = 0;  // the Data End record's offset, or where the records stop
  std::uint32_t data_crc_ = 0;
  std::map<std::uint16_t, std::pair<std::string, std::string>> schemas_;  // id -> name, encoding
  std::map<std::uint16_t, McapChannel> channels_;
  std::map<std::uint64_t, std::set<std::uint16_t>> chunk_channels_;  // chunk offset -> its channels
  std::set<std::uint64_t> verified_;  // the chunks whose CRC has been checked
  std::set<std::uint16_t> wanted_;
  // The walk: the next top-level record, and inside the current chunk.
  std::uint64_t at_ = 0;
  std::vector<std::uint8_t> chunk_;
  const std::uint8_t* chunk_data_ = nullptr;
  std::uint64_t chunk_at_ = 0, chunk_pos_ = 0, chunk_size_ = 0;
};

}  // namespace esoc::ros2
