// MCAP's framing, shared by its reader and writer (mcap.dev/spec, version
// 0): the magic at both ends of a file, then records, each an opcode byte
// and a little-endian uint64 length; strings and byte arrays lead with a
// uint32 length, maps with a uint32 byte length; chunks hold records of
// their own, compressed whole.
#pragma once

#include <cstdint>

namespace esoc::ros2::mcap {

inline constexpr std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};

enum Opcode : std::uint8_t {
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

inline constexpr std::uint64_t kRecordHead = 9;              // opcode and length
inline constexpr std::uint64_t kFooterRecord = kRecordHead + 20;  // summary start, offset start, CRC
inline constexpr std::uint64_t kDataEndRecord = kRecordHead + 4;  // the data section's CRC

}  // namespace esoc::ros2::mcap
