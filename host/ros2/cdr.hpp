// CDR, the encoding of ROS 2 messages (OMG CDR as rmw's DDS layers write
// it, XCDR1): a 4-byte encapsulation header saying the byte order (00 00
// big-endian, 00 01 little-endian), then each field in declaration order,
// aligned to its own size counted from the end of the header; strings and
// sequences lead with a uint32 count (a string's counts its NUL).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

namespace esoc::ros2 {

// Reads one message's fields in order; every read is bounds-checked and
// throws std::invalid_argument naming the field, where it is and what was
// expected. The bytes are the caller's and must outlive the reader.
class CdrReader {
 public:
  CdrReader(const std::uint8_t* data, std::size_t size);

  template <class T>
  T read(const char* field) {
    static_assert(std::is_arithmetic_v<T>, "CDR primitives only");
    align(sizeof(T), field);
    need(sizeof(T), field);
    unsigned char b[sizeof(T)];
    for (std::size_t i = 0; i < sizeof(T); ++i) b[i] = data_[pos_ + (swap_ ? sizeof(T) - 1 - i : i)];
    pos_ += sizeof(T);
    T v;
    static_assert(sizeof(v) == sizeof(b));
    std::memcpy(&v, b, sizeof(T));
    return v;
  }
  bool boolean(const char* field);
  std::string string(const char* field);
  // A sequence's element count, checked against the bytes left at
  // `min_element_bytes` each (so no count allocates more than the message holds).
  std::uint32_t sequence(const char* field, std::size_t min_element_bytes);
  // `n` raw bytes (a uint8[] field's), in place.
  const std::uint8_t* bytes(const char* field, std::size_t n);

  bool big_endian() const { return big_endian_; }
  std::size_t position() const { return pos_; }

 private:
  void align(std::size_t n, const char* field);
  void need(std::size_t n, const char* field) const;

  const std::uint8_t* data_;
  std::size_t size_, pos_ = 0;  // pos_ from the end of the header
  bool big_endian_ = false, swap_ = false;
};

// Writes a message in the host's byte order, its header saying which (00 01
// 00 00 on every platform ROS 2 runs on).
class CdrWriter {
 public:
  CdrWriter();

  template <class T>
  void write(T v) {
    static_assert(std::is_arithmetic_v<T>, "CDR primitives only");
    align(sizeof(T));
    const auto* b = reinterpret_cast<const std::uint8_t*>(&v);
    data_.insert(data_.end(), b, b + sizeof(T));
  }
  void boolean(bool v) { write<std::uint8_t>(v ? 1 : 0); }
  void string(const std::string& s);
  void sequence(std::uint32_t count) { write(count); }
  void bytes(const void* p, std::size_t n);

  const std::vector<std::uint8_t>& data() const { return data_; }

 private:
  void align(std::size_t n);
  std::vector<std::uint8_t> data_;
};

}  // namespace esoc::ros2
