// A message kept as the bytes it came in: the bag source reads them from
// the bag, the live node subscribes to Serialized<M> (roscpp hands over the
// bytes of an M, same type name and MD5). Either way the lengths are
// checked (serialized_check) before roscpp's deserialiser sizes a vector
// by them, so one message that lies costs an error, not a 4 GB allocation.
#pragma once

#include <ros/message_traits.h>
#include <ros/serialization.h>
#include <ros/time.h>

#include <boost/shared_ptr.hpp>
#include <cstdint>
#include <cstring>
#include <vector>

namespace esoc::ros1 {

template <class M>
struct Serialized {
  using ConstPtr = boost::shared_ptr<const Serialized>;
  std::vector<std::uint8_t> bytes;
};

// The M in `bytes`, once `check` (which throws std::invalid_argument
// naming the field) passes them.
template <class M>
M deserialize_checked(const std::vector<std::uint8_t>& bytes, void (*check)(const std::uint8_t*, std::size_t)) {
  check(bytes.data(), bytes.size());
  M m;
  ros::serialization::IStream in(const_cast<std::uint8_t*>(bytes.data()), static_cast<std::uint32_t>(bytes.size()));
  ros::serialization::deserialize(in, m);
  return m;
}

// The stamp of a message that starts with a std_msgs/Header (seq, then
// stamp), to name it when the rest cannot be read; 0 when it is shorter.
inline ros::Time header_stamp(const std::vector<std::uint8_t>& bytes) {
  std::uint32_t t[2] = {0, 0};
  if (bytes.size() >= 12) std::memcpy(t, bytes.data() + 4, 8);
  return ros::Time(t[0], t[1] < 1000000000u ? t[1] : 0);
}

}  // namespace esoc::ros1

namespace ros::message_traits {

template <class M>
struct IsMessage<esoc::ros1::Serialized<M>> : TrueType {};
template <class M>
struct IsMessage<const esoc::ros1::Serialized<M>> : TrueType {};
template <class M>
struct MD5Sum<esoc::ros1::Serialized<M>> {
  static const char* value() { return MD5Sum<M>::value(); }
  static const char* value(const esoc::ros1::Serialized<M>&) { return value(); }
};
template <class M>
struct DataType<esoc::ros1::Serialized<M>> {
  static const char* value() { return DataType<M>::value(); }
  static const char* value(const esoc::ros1::Serialized<M>&) { return value(); }
};
template <class M>
struct Definition<esoc::ros1::Serialized<M>> {
  static const char* value() { return Definition<M>::value(); }
  static const char* value(const esoc::ros1::Serialized<M>&) { return value(); }
};

}  // namespace ros::message_traits

namespace ros::serialization {

// The bytes as they are, both ways (roscpp gives read() one message's).
template <class M>
struct Serializer<esoc::ros1::Serialized<M>> {
  template <class Stream>
  static void write(Stream& stream, const esoc::ros1::Serialized<M>& m) {
    if (!m.bytes.empty()) std::memcpy(stream.advance(m.bytes.size()), m.bytes.data(), m.bytes.size());
  }
  template <class Stream>
  static void read(Stream& stream, esoc::ros1::Serialized<M>& m) {
    const std::uint32_t n = stream.getLength();
    m.bytes.resize(n);
    if (n) std::memcpy(m.bytes.data(), stream.advance(n), n);
  }
  static std::uint32_t serializedLength(const esoc::ros1::Serialized<M>& m) {
    return static_cast<std::uint32_t>(m.bytes.size());
  }
};

}  // namespace ros::serialization
