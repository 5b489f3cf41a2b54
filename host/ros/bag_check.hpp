// A ROS 1 bag's records checked before rosbag_storage reads them.
// rosbag_storage trusts every length and offset in the file: a header
// length it allocates before reading (4 GB from a flipped byte), index
// offsets and record lengths it follows past the end of its chunk buffer.
// check_bag walks what Bag::open and a View will read (format 2.0: the
// version line, the bag header, the connection and chunk-info records at
// index_pos, each chunk's header and index records, and, decompressing each
// chunk, the record every index entry points to) and throws a
// std::runtime_error naming the bag, the byte offset and what was expected
// at the first thing out of bounds, so that rosbag then only sees a bag
// whose every length and offset is inside the file.
#pragma once

#include <cstdint>
#include <string>

namespace esoc::ros1 {

// A chunk's decompressed size above this is refused (rosbag writes 768 KB
// chunks; a chunk holds at least one message: a 128-beam cloud is ~13 MB).
constexpr std::uint32_t kMaxBagChunkBytes = 256u << 20;

struct BagCheck {
  std::uint32_t connections = 0, chunks = 0;
  std::uint64_t messages = 0;  // index entries
};

BagCheck check_bag(const std::string& path);

}  // namespace esoc::ros1
