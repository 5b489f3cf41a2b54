#include "ros2/mcap_writer.hpp"

#include <algorithm>
#include <stdexcept>

#include <libdeflate.h>
#include <zstd.h>

#include "ros2/mcap_format.hpp"

namespace esoc::ros2 {
namespace {

using namespace mcap;

// A record's fields, little-endian, MCAP's strings and maps.
class Record {
 public:
  explicit Record(std::uint8_t op) : b_{op, 0, 0, 0, 0, 0, 0, 0, 0} {}
  template <class T>
  Record& number(T v) {
    for (std::size_t i = 0; i < sizeof(T); ++i) b_.push_back(static_cast<std::uint8_t>(std::uint64_t(v) >> (8 * i)));
    return *this;
  }
  Record& string(const std::string& s) {
    number(static_cast<std::uint32_t>(s.size()));
    b_.insert(b_.end(), s.begin(), s.end());
    return *this;
  }
  Record& bytes(const std::uint8_t* p, std::size_t n, bool wide) {
    if (wide) number(static_cast<std::uint64_t>(n));
    else number(static_cast<std::uint32_t>(n));
    b_.insert(b_.end(), p, p + n);
    return *this;
  }
  Record& offsets(const std::map<std::uint16_t, std::uint64_t>& m) {
    number(static_cast<std::uint32_t>(m.size() * 10));
    for (const auto& [k, v] : m) number(k).number(v);
    return *this;
  }
  std::vector<std::uint8_t> done() {
    const std::uint64_t n = b_.size() - kRecordHead;
    for (int i = 0; i < 8; ++i) b_[1 + i] = static_cast<std::uint8_t>(n >> (8 * i));
    return std::move(b_);
  }

 private:
  std::vector<std::uint8_t> b_;
};

std::uint32_t crc_of(std::uint32_t crc, const std::uint8_t* p, std::size_t n) {
  return libdeflate_crc32(crc, p, n);
}

}  // namespace

McapWriter::McapWriter(std::ostream& out, const std::string& profile, std::size_t chunk_bytes)
    : out_(out), chunk_bytes_(chunk_bytes) {
  emit(std::vector<std::uint8_t>(kMagic, kMagic + sizeof(kMagic)));
  emit(Record(kHeader).string(profile).string("esoc-lam").done());
}

void McapWriter::emit(const std::vector<std::uint8_t>& r) {
  out_.write(reinterpret_cast<const char*>(r.data()), static_cast<std::streamsize>(r.size()));
  crc_ = crc_of(crc_, r.data(), r.size());
  written_ += r.size();
}

std::uint16_t McapWriter::add_schema(const std::string& name, const std::string& encoding, const std::string& data) {
  const auto id = static_cast<std::uint16_t>(schemas_.size() + 1);
  schemas_.push_back(Record(kSchema)
                         .number(id)
                         .string(name)
                         .string(encoding)
                         .bytes(reinterpret_cast<const std::uint8_t*>(data.data()), data.size(), false)
                         .done());
  chunk_.insert(chunk_.end(), schemas_.back().begin(), schemas_.back().end());
  return id;
}

std::uint16_t McapWriter::add_channel(const std::string& topic, const std::string& message_encoding,
                                      std::uint16_t schema) {
  const auto id = static_cast<std::uint16_t>(channels_.size());
  channels_.push_back(Record(kChannel)
                          .number(id)
                          .number(schema)
                          .string(topic)
                          .string(message_encoding)
                          .number(std::uint32_t(0))  // no metadata
                          .done());
  chunk_.insert(chunk_.end(), channels_.back().begin(), channels_.back().end());
  counts_[id] = 0;
  return id;
}

void McapWriter::add_message(std::uint16_t channel, std::uint64_t log_time_ns, const std::vector<std::uint8_t>& data) {
  if (chunk_messages_.empty()) chunk_start_ = chunk_end_ = log_time_ns;
  chunk_start_ = std::min(chunk_start_, log_time_ns);
  chunk_end_ = std::max(chunk_end_, log_time_ns);
  chunk_messages_[channel].emplace_back(log_time_ns, chunk_.size());
  Record r(kMessage);
  r.number(channel).number(sequence_++).number(log_time_ns).number(log_time_ns);
  std::vector<std::uint8_t> m = r.done();
  const std::uint64_t n = m.size() - kRecordHead + data.size();
  for (int i = 0; i < 8; ++i) m[1 + i] = static_cast<std::uint8_t>(n >> (8 * i));
  chunk_.insert(chunk_.end(), m.begin(), m.end());
  chunk_.insert(chunk_.end(), data.begin(), data.end());
  if (messages_ == 0) first_time_ = last_time_ = log_time_ns;
  first_time_ = std::min(first_time_, log_time_ns);
  last_time_ = std::max(last_time_, log_time_ns);
  ++messages_;
  ++counts_[channel];
  if (chunk_.size() >= chunk_bytes_) flush_chunk();
}

void McapWriter::flush_chunk() {
  if (chunk_.empty()) return;
  std::vector<std::uint8_t> packed(ZSTD_compressBound(chunk_.size()));
  const std::size_t n = ZSTD_compress(packed.data(), packed.size(), chunk_.data(), chunk_.size(), 3);
  if (ZSTD_isError(n)) throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(n));
  const std::uint64_t offset = written_;
  emit(Record(kChunk)
           .number(chunk_start_)
           .number(chunk_end_)
           .number(static_cast<std::uint64_t>(chunk_.size()))
           .number(crc_of(0, chunk_.data(), chunk_.size()))
           .string("zstd")
           .bytes(packed.data(), n, true)
           .done());
  Index index{chunk_start_, chunk_end_, offset, written_ - offset, {}, 0, n, chunk_.size()};
  const std::uint64_t indexes_start = written_;
  for (const auto& [channel, entries] : chunk_messages_) {
    index.message_index_offsets[channel] = written_;
    Record r(kMessageIndex);
    r.number(channel).number(static_cast<std::uint32_t>(entries.size() * 16));
    for (const auto& [time, at] : entries) r.number(time).number(at);
    emit(r.done());
  }
  index.message_index_length = written_ - indexes_start;
  indexes_.push_back(std::move(index));
  chunk_.clear();
  chunk_messages_.clear();
}

void McapWriter::finish() {
  flush_chunk();
  emit(Record(kDataEnd).number(crc_).done());
  const std::uint64_t summary_start = written_;
  std::uint32_t summary_crc = 0;
  const auto summary = [&](const std::vector<std::uint8_t>& r) {
    summary_crc = crc_of(summary_crc, r.data(), r.size());
    emit(r);
  };
  for (const auto& s : schemas_) summary(s);
  for (const auto& c : channels_) summary(c);
  Record stats(kStatistics);
  stats.number(messages_)
      .number(static_cast<std::uint16_t>(schemas_.size()))
      .number(static_cast<std::uint32_t>(channels_.size()))
      .number(std::uint32_t(0))  // attachments
      .number(std::uint32_t(0))  // metadata
      .number(static_cast<std::uint32_t>(indexes_.size()))
      .number(first_time_)
      .number(last_time_);
  stats.number(static_cast<std::uint32_t>(counts_.size() * 10));
  for (const auto& [channel, n] : counts_) stats.number(channel).number(n);
  summary(stats.done());
  for (const Index& i : indexes_)
    summary(Record(kChunkIndex)
                .number(i.start_time)
                .number(i.end_time)
                .number(i.offset)
                .number(i.length)
                .offsets(i.message_index_offsets)
                .number(i.message_index_length)
                .string("zstd")
                .number(i.compressed)
                .number(i.uncompressed)
                .done());
  // The footer's CRC covers the summary and the footer up to the CRC.
  std::vector<std::uint8_t> footer = Record(kFooter).number(summary_start).number(std::uint64_t(0)).done();
  for (int i = 0; i < 4; ++i) footer.push_back(0);
  const std::uint64_t length = footer.size() - kRecordHead;
  for (int i = 0; i < 8; ++i) footer[1 + i] = static_cast<std::uint8_t>(length >> (8 * i));
  const std::uint32_t crc = crc_of(summary_crc, footer.data(), footer.size() - 4);
  for (int i = 0; i < 4; ++i) footer[footer.size() - 4 + i] = static_cast<std::uint8_t>(crc >> (8 * i));
  emit(footer);
  emit(std::vector<std::uint8_t>(kMagic, kMagic + sizeof(kMagic)));
}

}  // namespace esoc::ros2
