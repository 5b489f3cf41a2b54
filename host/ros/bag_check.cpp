#include "ros/bag_check.hpp"

#include <bzlib.h>
#include <fcntl.h>
#include <roslz4/lz4s.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>
#include <vector>

namespace esoc::ros1 {
namespace {

// The bag format 2.0 record ops (wiki.ros.org/Bags/Format/2.0).
constexpr std::uint8_t kMessageDefinition = 0x01, kMessage = 0x02, kBagHeader = 0x03, kIndex = 0x04, kChunk = 0x05,
                       kChunkInfo = 0x06, kConnection = 0x07;
// ros::Header::parse refuses a field longer than this.
constexpr std::uint32_t kMaxField = 1000000;

std::uint32_t u32_at(const std::uint8_t* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  return v;  // the format's byte order, little-endian, is the host's (x86-64, Cortex-A9)
}

// The bag file, read by offset; every read inside it or an error at that offset.
class BagFile {
 public:
  // O_NONBLOCK: a FIFO is refused below, not waited on for a writer.
  explicit BagFile(const std::string& path) : path_(path), fd_(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)) {
    if (fd_ < 0) throw std::runtime_error(path + ": cannot read: " + std::strerror(errno));
    struct stat st {};
    if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
      ::close(fd_);
      throw std::runtime_error(path + ": cannot read: not a regular file");
    }
    size_ = static_cast<std::uint64_t>(st.st_size);
  }
  ~BagFile() { ::close(fd_); }
  BagFile(const BagFile&) = delete;
  BagFile& operator=(const BagFile&) = delete;

  std::uint64_t size() const { return size_; }

  [[noreturn]] void fail(std::uint64_t at, const std::string& what) const {
    throw std::runtime_error(path_ + ": not a readable ROS bag: byte " + std::to_string(at) + ": " + what);
  }

  // `n` bytes at `at`, which must lie inside the file (`what` names them).
  std::vector<std::uint8_t> read(std::uint64_t at, std::uint64_t n, const char* what) const {
    if (at > size_ || n > size_ - at)
      fail(at, std::string(what) + " of " + std::to_string(n) + " bytes runs past the end of the file (" +
                   std::to_string(size_) + " bytes)");
    std::vector<std::uint8_t> bytes(n);
    std::uint64_t done = 0;
    while (done < n) {
      const ssize_t got = ::pread(fd_, bytes.data() + done, n - done, static_cast<off_t>(at + done));
      if (got <= 0) fail(at + done, std::string("read failed: ") + (got < 0 ? std::strerror(errno) : "end of file"));
      done += static_cast<std::uint64_t>(got);
    }
    return bytes;
  }

  std::uint32_t u32(std::uint64_t at, const char* what) const { return u32_at(read(at, 4, what).data()); }

 private:
  std::string path_;
  int fd_;
  std::uint64_t size_ = 0;
};

// A record header's fields, as ros::Header::parse reads them (a later field
// of the same name wins), each checked to lie inside the header first.
class Fields {
 public:
  Fields(const std::uint8_t* p, std::uint32_t size, std::uint64_t at, const BagFile& file) : at_(at), file_(file) {
    std::uint32_t used = 0;
    while (used < size) {
      if (size - used < 4) file.fail(at + used, "a header field's length is cut off by the header's end");
      const std::uint32_t len = u32_at(p + used);
      if (len > kMaxField || len > size - used - 4)
        file.fail(at + used, "a header field of " + std::to_string(len) + " bytes runs past the header's end (" +
                                 std::to_string(size - used - 4) + " left)");
      const std::string field(reinterpret_cast<const char*>(p + used + 4), len);
      const std::size_t eq = field.find('=');
      if (eq == std::string::npos) file.fail(at + used, "a header field without '='");
      values_[field.substr(0, eq)] = field.substr(eq + 1);
      used += 4 + len;
    }
  }

  const std::string& text(const char* name) const {
    const auto v = values_.find(name);
    if (v == values_.end()) file_.fail(at_, std::string("the record has no '") + name + "' field");
    return v->second;
  }

  template <class T>
  T number(const char* name) const {
    const std::string& v = text(name);
    if (v.size() != sizeof(T))
      file_.fail(at_, std::string("field '") + name + "' has " + std::to_string(v.size()) + " bytes, expected " +
                          std::to_string(sizeof(T)));
    T n;
    std::memcpy(&n, v.data(), sizeof(T));
    return n;
  }

  void expect_op(std::uint8_t op, const char* record) const {
    if (number<std::uint8_t>("op") != op)
      file_.fail(at_, "expected a " + std::string(record) + " record (op " + std::to_string(op) + "), found op " +
                          std::to_string(number<std::uint8_t>("op")));
  }

 private:
  std::map<std::string, std::string> values_;
  std::uint64_t at_;
  const BagFile& file_;
};

// A record in the file: <header_len><header><data_len><data>.
struct Record {
  std::uint64_t at = 0, data_at = 0, end = 0;
  std::uint32_t data_len = 0;
  std::unique_ptr<Fields> fields;
};

Record record_at(const BagFile& file, std::uint64_t at, std::uint8_t op, const char* what) {
  Record r;
  r.at = at;
  const std::uint32_t header_len = file.u32(at, what);
  const std::vector<std::uint8_t> header = file.read(at + 4, header_len, what);
  r.fields = std::make_unique<Fields>(header.data(), header_len, at + 4, file);
  r.fields->expect_op(op, what);
  r.data_len = file.u32(at + 4 + header_len, what);
  r.data_at = at + 8 + header_len;
  if (r.data_len > file.size() - r.data_at)
    file.fail(at,
              std::string(what) + "'s data of " + std::to_string(r.data_len) + " bytes runs past the end of the file");
  r.end = r.data_at + r.data_len;
  return r;
}

// A connection record's data is a header too: <len><fields>, read by
// rosbag as a second header.
void check_connection(const BagFile& file, Record& r, std::set<std::uint32_t>& ids) {
  ids.insert(r.fields->number<std::uint32_t>("conn"));
  r.fields->text("topic");
  const std::vector<std::uint8_t> data = file.read(r.data_at, r.data_len, "connection header");
  Fields(data.data(), r.data_len, r.data_at, file);
}

// A bz2 chunk decompressed as a stream, so that memory follows the data
// rather than the size the header claims (bzip2 has no useful bound on its
// ratio); exactly `size` bytes or an error.
std::vector<std::uint8_t> bz2_chunk(const BagFile& file, const Record& chunk, std::vector<std::uint8_t>& stored,
                                    std::uint32_t size) {
  bz_stream z{};
  if (BZ2_bzDecompressInit(&z, 0, 0) != BZ_OK) file.fail(chunk.data_at, "bz2: cannot start decompressing");
  std::vector<std::uint8_t> out;
  z.next_in = reinterpret_cast<char*>(stored.data());
  z.avail_in = chunk.data_len;
  int status = BZ_OK;
  while (status == BZ_OK && out.size() <= size) {
    const std::size_t have = out.size();
    out.resize(std::min<std::size_t>(have + (1u << 16), std::size_t(size) + 1));
    z.next_out = reinterpret_cast<char*>(out.data() + have);
    z.avail_out = static_cast<unsigned>(out.size() - have);
    status = BZ2_bzDecompress(&z);
    out.resize(out.size() - z.avail_out);
    if (status == BZ_OK && z.avail_in == 0 && z.avail_out > 0) break;  // input ended before the stream did
  }
  BZ2_bzDecompressEnd(&z);
  if (status != BZ_STREAM_END || out.size() != size)
    file.fail(chunk.data_at, "bz2 chunk data does not decompress to its " + std::to_string(size) + " bytes");
  return out;
}

// The chunk's data as rosbag holds it after decompressing.
std::vector<std::uint8_t> chunk_data(const BagFile& file, const Record& chunk) {
  const std::string& compression = chunk.fields->text("compression");
  const std::uint32_t size = chunk.fields->number<std::uint32_t>("size");
  if (size > kMaxBagChunkBytes)
    file.fail(chunk.at, "a chunk that decompresses to " + std::to_string(size) + " bytes, more than the " +
                            std::to_string(kMaxBagChunkBytes) + " this reads");
  std::vector<std::uint8_t> stored = file.read(chunk.data_at, chunk.data_len, "chunk data");
  if (compression == "none") {
    if (size != chunk.data_len)
      file.fail(chunk.at, "an uncompressed chunk of " + std::to_string(chunk.data_len) + " bytes says size " +
                              std::to_string(size));
    return stored;
  }
  if (compression == "bz2") return bz2_chunk(file, chunk, stored, size);
  if (compression != "lz4") file.fail(chunk.at, "chunk compression '" + compression + "': expected none, bz2 or lz4");
  // An LZ4 byte stands for at most 255 (a match length's extension byte).
  if (size > 255 * std::uint64_t(chunk.data_len) + 4096)
    file.fail(chunk.at, "lz4 chunk data of " + std::to_string(chunk.data_len) + " bytes cannot decompress to " +
                            std::to_string(size));
  std::vector<std::uint8_t> out(size);
  unsigned int got = size;
  if (roslz4_buffToBuffDecompress(reinterpret_cast<char*>(stored.data()), chunk.data_len,
                                  reinterpret_cast<char*>(out.data()), &got) != ROSLZ4_OK ||
      got != size)
    file.fail(chunk.data_at, "lz4 chunk data does not decompress to its " + std::to_string(size) + " bytes");
  return out;
}

// What rosbag reads for an index entry at `offset` in the chunk: records
// (a connection or message definition may come first) up to a message,
// whose data it then reads.
void check_entry(const BagFile& file, const std::vector<std::uint8_t>& chunk, std::uint64_t chunk_at,
                 std::uint32_t offset) {
  const std::uint64_t size = chunk.size();
  std::uint64_t at = offset;
  const auto fail = [&](const std::string& what) {
    file.fail(chunk_at, "index entry at offset " + std::to_string(offset) + " in the chunk: " + what);
  };
  for (;;) {
    if (size < 9 || at > size - 8) fail("no record header there (chunk of " + std::to_string(size) + " bytes)");
    const std::uint32_t header_len = u32_at(chunk.data() + at);
    if (header_len > size - at - 8) fail("a record header of " + std::to_string(header_len) + " bytes past the chunk");
    const Fields fields(chunk.data() + at + 4, header_len, chunk_at, file);
    const std::uint32_t data_len = u32_at(chunk.data() + at + 4 + header_len);
    at += 8 + header_len;
    const std::uint8_t op = fields.number<std::uint8_t>("op");
    if (op == kMessageDefinition || op == kConnection) continue;
    if (op != kMessage) fail("a record of op " + std::to_string(op) + ", expected a message");
    if (data_len > size - at) fail("a message of " + std::to_string(data_len) + " bytes past the chunk");
    return;
  }
}

}  // namespace

BagCheck check_bag(const std::string& path) {
  const BagFile file(path);
  static const std::string kVersion = "#ROSBAG V2.0\n";
  const std::vector<std::uint8_t> magic = file.read(0, std::min<std::uint64_t>(file.size(), 13), "version line");
  if (std::string(magic.begin(), magic.end()) != kVersion)
    file.fail(0, "expected the version line '#ROSBAG V2.0' (only bag format 2.0 is read)");

  const Record bag = record_at(file, kVersion.size(), kBagHeader, "bag header");
  const auto index_pos = bag.fields->number<std::uint64_t>("index_pos");
  BagCheck check;
  check.connections = bag.fields->number<std::uint32_t>("conn_count");
  check.chunks = bag.fields->number<std::uint32_t>("chunk_count");
  if (index_pos == 0) file.fail(bag.at, "the bag is not indexed (index_pos 0): run 'rosbag reindex' on it");

  std::uint64_t at = index_pos;
  std::set<std::uint32_t> connections;
  for (std::uint32_t i = 0; i < check.connections; ++i) {
    Record r = record_at(file, at, kConnection, "connection");
    check_connection(file, r, connections);
    at = r.end;
  }
  struct ChunkInfo {
    std::uint64_t pos;
    std::size_t connections;
  };
  std::vector<ChunkInfo> chunks;
  for (std::uint32_t i = 0; i < check.chunks; ++i) {
    const Record r = record_at(file, at, kChunkInfo, "chunk info");
    if (r.fields->number<std::uint32_t>("ver") != 1) file.fail(r.at, "chunk info version: expected 1");
    r.fields->number<std::uint64_t>("start_time");
    r.fields->number<std::uint64_t>("end_time");
    const auto count = r.fields->number<std::uint32_t>("count");
    if (r.data_len != std::uint64_t(count) * 8)
      file.fail(r.at, "chunk info of " + std::to_string(count) + " connections has " + std::to_string(r.data_len) +
                          " bytes of data, expected " + std::to_string(std::uint64_t(count) * 8));
    const std::vector<std::uint8_t> data = file.read(r.data_at, r.data_len, "chunk info data");
    std::set<std::uint32_t> ids;
    for (std::uint32_t c = 0; c < count; ++c) ids.insert(u32_at(data.data() + 8 * c));
    chunks.push_back({r.fields->number<std::uint64_t>("chunk_pos"), ids.size()});
    at = r.end;
  }

  for (const ChunkInfo& info : chunks) {
    const Record chunk = record_at(file, info.pos, kChunk, "chunk");
    const std::vector<std::uint8_t> data = chunk_data(file, chunk);
    at = chunk.end;
    for (std::size_t c = 0; c < info.connections; ++c) {
      const Record index = record_at(file, at, kIndex, "index");
      if (index.fields->number<std::uint32_t>("ver") != 1) file.fail(index.at, "index version: expected 1");
      const auto conn = index.fields->number<std::uint32_t>("conn");
      if (!connections.count(conn))
        file.fail(index.at, "index of connection " + std::to_string(conn) + ", not in the bag");
      const auto count = index.fields->number<std::uint32_t>("count");
      if (index.data_len != std::uint64_t(count) * 12)
        file.fail(index.at, "index of " + std::to_string(count) + " messages has " + std::to_string(index.data_len) +
                                " bytes of data, expected " + std::to_string(std::uint64_t(count) * 12));
      const std::vector<std::uint8_t> entries = file.read(index.data_at, index.data_len, "index data");
      for (std::uint32_t e = 0; e < count; ++e) check_entry(file, data, chunk.at, u32_at(entries.data() + 12 * e + 8));
      check.messages += count;
      at = index.end;
    }
  }
  return check;
}

}  // namespace esoc::ros1
