#include "ros2/mcap_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <functional>
#include <stdexcept>
#include <utility>

#include <fcntl.h>
#include <libdeflate.h>
#include <lz4frame.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zstd.h>

#include "ros2/mcap_format.hpp"

namespace esoc::ros2 {
namespace {

using namespace mcap;

// No writer makes chunks near this (rosbag2's are about 1 MB, the mcap
// library's 4 MB); a larger size is a corrupt length, refused before
// allocating, as a ROS 1 bag's chunk over it is.
constexpr std::uint64_t kMaxChunkBytes = std::uint64_t(256) << 20;
// LZ4 expands a block by at most 255 times (a match of 255-byte length
// codes); more claimed from so few bytes is a corrupt size.
constexpr std::uint64_t kMostLz4Ratio = 255;

// MCAP's CRC-32 (zlib's polynomial), by libdeflate's carry-less multiply:
// the CRCs cover every byte read, so their speed is the reader's.
std::uint32_t crc32_of(const std::uint8_t* p, std::uint64_t n) {
  return libdeflate_crc32(0, p, static_cast<std::size_t>(n));
}

const char* record_name(std::uint8_t op) {
  switch (op) {
    case kHeader: return "Header";
    case kFooter: return "Footer";
    case kSchema: return "Schema";
    case kChannel: return "Channel";
    case kMessage: return "Message";
    case kChunk: return "Chunk";
    case kChunkIndex: return "Chunk Index";
    case kStatistics: return "Statistics";
    case kDataEnd: return "Data End";
    default: return "record";
  }
}

// A record body's fields in order, each checked against the body's length.
class Fields {
 public:
  Fields(const std::uint8_t* p, std::uint64_t n, const char* record, const std::function<void(const std::string&)>& fail)
      : p_(p), n_(n), record_(record), fail_(fail) {}

  template <class T>
  T number(const char* field) {
    need(sizeof(T), field);
    T v = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i) v |= T(p_[at_ + i]) << (8 * i);  // little-endian
    at_ += sizeof(T);
    return v;
  }
  std::string string(const char* field) {
    const auto n = number<std::uint32_t>(field);
    need(n, field);
    std::string s(reinterpret_cast<const char*>(p_ + at_), n);
    at_ += n;
    return s;
  }
  // A byte array with a uint32 or (wide) uint64 length, in place.
  std::pair<const std::uint8_t*, std::uint64_t> bytes(const char* field, bool wide) {
    const std::uint64_t n = wide ? number<std::uint64_t>(field) : number<std::uint32_t>(field);
    need(n, field);
    const std::uint8_t* p = p_ + at_;
    at_ += n;
    return {p, n};
  }
  std::map<std::uint16_t, std::uint64_t> channel_offsets(const char* field) {
    const auto n = number<std::uint32_t>(field);
    need(n, field);
    Fields m(p_ + at_, n, record_, fail_);
    at_ += n;
    std::map<std::uint16_t, std::uint64_t> out;
    while (m.at_ < m.n_) {
      const auto channel = m.number<std::uint16_t>(field);
      out[channel] = m.number<std::uint64_t>(field);
    }
    return out;
  }
  void skip_map(const char* field) {
    const auto n = number<std::uint32_t>(field);
    need(n, field);
    at_ += n;
  }
  std::pair<const std::uint8_t*, std::uint64_t> rest() const { return {p_ + at_, n_ - at_}; }

 private:
  void need(std::uint64_t n, const char* field) {
    if (n > n_ - at_)
      fail_(std::string(record_) + " record of " + std::to_string(n_) + " bytes ends before its " + field + " (" +
            std::to_string(n) + " bytes at byte " + std::to_string(at_) + " of it)");
  }

  const std::uint8_t* p_;
  std::uint64_t n_, at_ = 0;
  const char* record_;
  const std::function<void(const std::string&)>& fail_;
};

}  // namespace

McapReader::McapReader(const std::string& path) : path_(path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);  // a FIFO is refused, not waited on
  if (fd < 0) throw std::runtime_error(path + ": cannot open: " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw std::runtime_error(path + ": cannot read: not a regular file");
  }
  size_ = static_cast<std::size_t>(st.st_size);
  if (size_ > 0) {
    void* m = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, fd, 0);
    if (m == MAP_FAILED) {
      const int e = errno;
      ::close(fd);
      throw std::runtime_error(path + ": cannot map: " + std::strerror(e));
    }
    file_ = static_cast<const std::uint8_t*>(m);
    mapped_ = true;
  }
  ::close(fd);
  try {
    open();
  } catch (...) {
    if (mapped_) ::munmap(const_cast<std::uint8_t*>(file_), size_);
    throw;
  }
}

McapReader::McapReader(std::string name, const std::uint8_t* data, std::size_t size)
    : path_(std::move(name)), file_(data), size_(size) {
  open();
}

McapReader::~McapReader() {
  if (mapped_) ::munmap(const_cast<std::uint8_t*>(file_), size_);
}

void McapReader::open() {
  if (size_ < sizeof(kMagic) || std::memcmp(file_, kMagic, sizeof(kMagic)) != 0)
    fail(0, "not an MCAP file: expected its magic bytes 89 4D 43 41 50 30 0D 0A");
  // A whole file ends in the Footer and the magic again; one cut short does not.
  const std::uint64_t footer = size_ - sizeof(kMagic) - kFooterRecord;
  const bool whole = size_ >= 2 * sizeof(kMagic) + kFooterRecord &&
                     std::memcmp(file_ + size_ - sizeof(kMagic), kMagic, sizeof(kMagic)) == 0 &&
                     file_[footer] == kFooter;
  std::uint64_t summary_start = 0;
  if (whole) {
    const std::function<void(const std::string&)> f = [&](const std::string& w) { fail(footer, w); };
    Fields fields(file_ + footer + kRecordHead, kFooterRecord - kRecordHead, "Footer", f);
    summary_start = fields.number<std::uint64_t>("summary_start");
    fields.number<std::uint64_t>("summary_offset_start");
    const auto crc = fields.number<std::uint32_t>("summary_crc");
    if (summary_start != 0 && (summary_start < sizeof(kMagic) || summary_start > footer))
      fail(footer, "summary_start " + std::to_string(summary_start) + " is outside the file's records");
    const std::uint64_t from = summary_start ? summary_start : footer;
    // The summary CRC covers the summary and the Footer up to the CRC itself.
    if (crc != 0 && crc32_of(file_ + from, footer + kFooterRecord - 4 - from) != crc)
      fail(footer, "the summary's CRC does not match its bytes");
    data_end_ = from >= kDataEndRecord ? from - kDataEndRecord : 0;
    if (data_end_ < sizeof(kMagic) || file_[data_end_] != kDataEnd)
      fail(from, "expected the Data End record before the summary");
    data_crc_ = Fields(file_ + data_end_ + kRecordHead, 4, "Data End", f).number<std::uint32_t>("data_section_crc");
  } else {
    data_end_ = size_;  // the walk stops at the Data End record, if any
  }
  if (summary_start != 0) open_summary(summary_start);
  if (!summary_) scan_linear();
  check_data_crc();
  start({});
}

void McapReader::fail(std::uint64_t at, const std::string& what) const {
  throw std::runtime_error(path_ + ": byte " + std::to_string(at) + ": " + what);
}

void McapReader::add_schema(std::uint64_t at, const std::uint8_t* body, std::uint64_t length) {
  const std::function<void(const std::string&)> f = [&](const std::string& w) { fail(at, w); };
  Fields fields(body, length, "Schema", f);
  const auto id = fields.number<std::uint16_t>("id");
  std::string name = fields.string("name");
  std::string encoding = fields.string("encoding");
  fields.bytes("data", false);
  if (id == 0) fail(at, "a Schema record with id 0, which means no schema");
  schemas_[id] = {std::move(name), std::move(encoding)};
}

void McapReader::add_channel(std::uint64_t at, const std::uint8_t* body, std::uint64_t length) {
  const std::function<void(const std::string&)> f = [&](const std::string& w) { fail(at, w); };
  Fields fields(body, length, "Channel", f);
  McapChannel c;
  c.id = fields.number<std::uint16_t>("id");
  const auto schema = fields.number<std::uint16_t>("schema_id");
  c.topic = fields.string("topic");
  c.message_encoding = fields.string("message_encoding");
  fields.skip_map("metadata");
  if (schema != 0) {
    const auto s = schemas_.find(schema);
    if (s == schemas_.end())
      fail(at, "channel " + std::to_string(c.id) + " (" + c.topic + ") names schema " + std::to_string(schema) +
                   ", which no Schema record before it defines");
    c.schema_name = s->second.first;
    c.schema_encoding = s->second.second;
  }
  channels_.emplace(c.id, std::move(c));
}

void McapReader::open_summary(std::uint64_t summary_start) {
  const std::uint64_t end = size_ - sizeof(kMagic) - kFooterRecord;
  for (std::uint64_t at = summary_start; at < end;) {
    if (end - at < kRecordHead) fail(at, "a record head runs into the Footer");
    const std::uint8_t op = file_[at];
    std::uint64_t length = 0;
    for (int i = 0; i < 8; ++i) length |= std::uint64_t(file_[at + 1 + i]) << (8 * i);
    if (length > end - at - kRecordHead)
      fail(at, std::string(record_name(op)) + " record of " + std::to_string(length) + " bytes runs into the Footer");
    const std::uint8_t* body = file_ + at + kRecordHead;
    if (op == kSchema) add_schema(at, body, length);
    if (op == kChannel) add_channel(at, body, length);
    if (op == kChunkIndex) {
      const std::function<void(const std::string&)> f = [&](const std::string& w) { fail(at, w); };
      Fields fields(body, length, "Chunk Index", f);
      fields.number<std::uint64_t>("message_start_time");
      fields.number<std::uint64_t>("message_end_time");
      const auto offset = fields.number<std::uint64_t>("chunk_start_offset");
      fields.number<std::uint64_t>("chunk_length");
      std::set<std::uint16_t>& ids = chunk_channels_[offset];
      for (const auto& [id, index_offset] : fields.channel_offsets("message_index_offsets")) ids.insert(id);
    }
    at += kRecordHead + length;
  }
  // A summary that lists no channel (a writer may leave them out) says nothing
  // the data section does not: read that instead.
  summary_ = !channels_.empty();
  if (!summary_) chunk_channels_.clear();
}

void McapReader::scan_linear() {
  schemas_.clear();
  channels_.clear();
  at_ = sizeof(kMagic);
  chunk_data_ = nullptr;
  wanted_.clear();
  while (step(nullptr, true)) {
  }
}

void McapReader::check_data_crc() {
  if (data_crc_ != 0 && crc32_of(file_, data_end_) != data_crc_)
    fail(data_end_, "the data section's CRC does not match its bytes");
}

void McapReader::start(const std::set<std::uint16_t>& wanted) {
  wanted_ = wanted;
  at_ = sizeof(kMagic);
  chunk_data_ = nullptr;
}

bool McapReader::next(RawMessage& message) { return step(&message, false); }

void McapReader::load_chunk(std::uint64_t at, const std::uint8_t* body, std::uint64_t length) {
  const std::function<void(const std::string&)> f = [&](const std::string& w) { fail(at, w); };
  Fields fields(body, length, "Chunk", f);
  fields.number<std::uint64_t>("message_start_time");
  fields.number<std::uint64_t>("message_end_time");
  const auto size = fields.number<std::uint64_t>("uncompressed_size");
  const auto crc = fields.number<std::uint32_t>("uncompressed_crc");
  const std::string compression = fields.string("compression");
  const auto [records, stored] = fields.bytes("records", true);
  if (size > kMaxChunkBytes)
    fail(at, "a chunk of " + std::to_string(size) + " bytes uncompressed, expected at most " +
                 std::to_string(kMaxChunkBytes));
  if (compression.empty()) {
    if (stored != size)
      fail(at, "an uncompressed chunk of " + std::to_string(stored) + " bytes says it has " + std::to_string(size));
    chunk_data_ = records;
  } else if (compression == "zstd") {
    const unsigned long long content = ZSTD_getFrameContentSize(records, stored);
    if (content == ZSTD_CONTENTSIZE_ERROR) fail(at, "a zstd chunk whose records are not a zstd frame");
    if (content != ZSTD_CONTENTSIZE_UNKNOWN && content != size)
      fail(at, "a zstd chunk whose frame holds " + std::to_string(content) + " bytes, its record says " +
                   std::to_string(size));
    chunk_.resize(size);
    const std::size_t n = ZSTD_decompress(chunk_.data(), size, records, stored);
    if (ZSTD_isError(n)) fail(at, std::string("a zstd chunk that does not decompress: ") + ZSTD_getErrorName(n));
    if (n != size)
      fail(at, "a zstd chunk of " + std::to_string(n) + " bytes, its record says " + std::to_string(size));
    chunk_data_ = chunk_.data();
  } else if (compression == "lz4") {
    if (size > kMostLz4Ratio * stored + 64)
      fail(at, "an lz4 chunk of " + std::to_string(stored) + " bytes says it holds " + std::to_string(size) +
                   ", more than lz4 can expand them to");
    chunk_.resize(size);
    LZ4F_dctx* dctx = nullptr;
    if (LZ4F_isError(LZ4F_createDecompressionContext(&dctx, LZ4F_VERSION))) fail(at, "no LZ4 context");
    std::size_t out = 0, in = 0;
    std::size_t hint = 1;
    while (hint != 0 && in < stored) {
      std::size_t out_n = size - out, in_n = stored - in;
      hint = LZ4F_decompress(dctx, chunk_.data() + out, &out_n, records + in, &in_n, nullptr);
      if (LZ4F_isError(hint)) {
        const std::string e = LZ4F_getErrorName(hint);
        LZ4F_freeDecompressionContext(dctx);
        fail(at, "an lz4 chunk that does not decompress: " + e);
      }
      out += out_n;
      in += in_n;
      if (out_n == 0 && in_n == 0) break;  // no progress: the output is full
    }
    LZ4F_freeDecompressionContext(dctx);
    if (hint != 0 || out != size)
      fail(at, "an lz4 chunk of " + std::to_string(out) + (hint != 0 ? "+ bytes" : " bytes") +
                   ", its record says " + std::to_string(size));
    chunk_data_ = chunk_.data();
  } else {
    fail(at, "chunk compression \"" + compression + "\", expected zstd, lz4 or none");
  }
  // Checked at the chunk's first read; a later pass reads the same bytes.
  if (crc != 0 && !verified_.count(at)) {
    if (crc32_of(chunk_data_, size) != crc) fail(at, "the chunk's CRC does not match its records");
    verified_.insert(at);
  }
  chunk_at_ = at;
  chunk_pos_ = 0;
  chunk_size_ = size;
}

bool McapReader::step(RawMessage* message, bool collect) {
  for (;;) {
    const bool inner = chunk_data_ != nullptr;
    if (inner && chunk_pos_ >= chunk_size_) {
      chunk_data_ = nullptr;
      continue;
    }
    const std::uint8_t* base = inner ? chunk_data_ : file_;
    const std::uint64_t pos = inner ? chunk_pos_ : at_;
    const std::uint64_t end = inner ? chunk_size_ : data_end_;
    const std::uint64_t where = inner ? chunk_at_ : at_;  // a chunk's records are named by the chunk's byte
    if (!inner && pos >= end) return false;
    if (end - pos < kRecordHead)
      fail(where, inner ? "the chunk ends inside a record's head" : "the file ends inside a record's head");
    const std::uint8_t op = base[pos];
    std::uint64_t length = 0;
    for (int i = 0; i < 8; ++i) length |= std::uint64_t(base[pos + 1 + i]) << (8 * i);
    if (length > end - pos - kRecordHead)
      fail(where, std::string(record_name(op)) + " record of " + std::to_string(length) + " bytes runs past the " +
                      (inner ? "chunk's end (" + std::to_string(chunk_size_) + " bytes)"
                             : "end of the file (" + std::to_string(size_) + " bytes)"));
    const std::uint8_t* body = base + pos + kRecordHead;
    (inner ? chunk_pos_ : at_) += kRecordHead + length;
    if (!inner && (op == kDataEnd || op == kFooter)) {
      if (collect && data_end_ == size_ && op == kDataEnd) {  // a linear read's stop
        data_end_ = pos;
        data_crc_ = Fields(body, length, "Data End", [&](const std::string& w) { fail(pos, w); })
                        .number<std::uint32_t>("data_section_crc");
      }
      at_ = data_end_;
      return false;
    }
    if (collect && op == kSchema) add_schema(where, body, length);
    if (collect && op == kChannel) add_channel(where, body, length);
    if (op == kChunk && !inner) {
      const auto listed = chunk_channels_.find(pos);
      // A chunk index without message indexes lists no channels: read it.
      const bool skip = !collect && !wanted_.empty() && listed != chunk_channels_.end() && !listed->second.empty() &&
                        std::none_of(listed->second.begin(), listed->second.end(),
                                     [&](std::uint16_t id) { return wanted_.count(id) != 0; });
      if (!skip) load_chunk(pos, body, length);
      continue;
    }
    if (op != kMessage || collect) continue;
    const std::function<void(const std::string&)> f = [&](const std::string& w) { fail(where, w); };
    Fields fields(body, length, "Message", f);
    const auto channel = fields.number<std::uint16_t>("channel_id");
    fields.number<std::uint32_t>("sequence");
    const auto log_time = fields.number<std::uint64_t>("log_time");
    fields.number<std::uint64_t>("publish_time");
    if (!channels_.count(channel))
      fail(where, "a message on channel " + std::to_string(channel) + ", which no Channel record defines");
    if (!wanted_.empty() && !wanted_.count(channel)) continue;
    const auto [data, n] = fields.rest();
    *message = {channel, log_time, data, n};
    return true;
  }
}

}  // namespace esoc::ros2
