#include "ros2/cdr.hpp"

#include <stdexcept>

namespace esoc::ros2 {
namespace {

constexpr std::size_t kHeader = 4;

bool host_big_endian() {
  const std::uint16_t one = 1;
  return *reinterpret_cast<const std::uint8_t*>(&one) == 0;
}

}  // namespace

CdrReader::CdrReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(0) {
  if (size < kHeader)
    throw std::invalid_argument("the message is " + std::to_string(size) +
                                " bytes, expected at least the 4-byte CDR encapsulation header");
  if (data[0] != 0 || data[1] > 1)
    throw std::invalid_argument("encapsulation " + std::to_string(data[0]) + " " + std::to_string(data[1]) +
                                ", expected plain CDR (00 00 big-endian or 00 01 little-endian)");
  data_ = data + kHeader;
  size_ = size - kHeader;
  big_endian_ = data[1] == 0;
  swap_ = big_endian_ != host_big_endian();
}

void CdrReader::need(std::size_t n, const char* field) const {
  if (n > size_ - pos_)
    throw std::invalid_argument(std::string(field) + " needs " + std::to_string(n) + " bytes at byte " +
                                std::to_string(pos_ + kHeader) + ", the message ends at " +
                                std::to_string(size_ + kHeader));
}

void CdrReader::align(std::size_t n, const char* field) {
  const std::size_t pad = (n - pos_ % n) % n;
  need(pad, field);
  pos_ += pad;
}

bool CdrReader::boolean(const char* field) {
  const auto v = read<std::uint8_t>(field);
  if (v > 1) throw std::invalid_argument(std::string(field) + " is " + std::to_string(v) + ", expected a bool (0 or 1)");
  return v == 1;
}

std::string CdrReader::string(const char* field) {
  const auto n = read<std::uint32_t>(field);
  if (n == 0) return {};  // some writers leave out an empty string's NUL
  const std::uint8_t* p = bytes(field, n);
  if (p[n - 1] != 0)
    throw std::invalid_argument(std::string(field) + " of " + std::to_string(n) +
                                " bytes does not end in NUL, expected a CDR string");
  return std::string(reinterpret_cast<const char*>(p), n - 1);
}

std::uint32_t CdrReader::sequence(const char* field, std::size_t min_element_bytes) {
  const auto n = read<std::uint32_t>(field);
  if (min_element_bytes && n > (size_ - pos_) / min_element_bytes)
    throw std::invalid_argument(std::string(field) + " has " + std::to_string(n) + " elements of at least " +
                                std::to_string(min_element_bytes) + " bytes, but " + std::to_string(size_ - pos_) +
                                " bytes are left");
  return n;
}

const std::uint8_t* CdrReader::bytes(const char* field, std::size_t n) {
  need(n, field);
  const std::uint8_t* p = data_ + pos_;
  pos_ += n;
  return p;
}

CdrWriter::CdrWriter() : data_{0, host_big_endian() ? std::uint8_t(0) : std::uint8_t(1), 0, 0} {}

void CdrWriter::align(std::size_t n) {
  while ((data_.size() - kHeader) % n) data_.push_back(0);
}

void CdrWriter::string(const std::string& s) {
  write(static_cast<std::uint32_t>(s.size() + 1));
  bytes(s.data(), s.size());
  data_.push_back(0);
}

void CdrWriter::bytes(const void* p, std::size_t n) {
  const auto* b = static_cast<const std::uint8_t*>(p);
  data_.insert(data_.end(), b, b + n);
}

}  // namespace esoc::ros2
