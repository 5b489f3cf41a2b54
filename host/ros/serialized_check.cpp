#include "ros/serialized_check.hpp"

#include <cstring>
#include <stdexcept>
#include <string>

namespace esoc::ros1 {
namespace {

// The bytes of one message, consumed field by field.
class Walk {
 public:
  Walk(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  void fixed(std::size_t n, const char* field) {
    if (n > size_ - at_)
      throw std::invalid_argument(std::string(field) + " needs " + std::to_string(n) + " bytes at byte " +
                                  std::to_string(at_) + " of the message, " + std::to_string(size_ - at_) + " left");
    at_ += n;
  }
  std::uint32_t length(const char* field) {
    const std::size_t at = at_;
    fixed(4, field);
    std::uint32_t n;
    std::memcpy(&n, data_ + at, 4);
    return n;
  }
  void string(const char* field) { fixed(length(field), field); }
  // An array's elements, each walked by `element` (each takes at least one
  // byte, so a false count runs out of bytes, not of time).
  template <class Element>
  void array(const char* field, Element element) {
    for (std::uint32_t n = length(field), i = 0; i < n; ++i) element(*this);
  }
  void header() {  // std_msgs/Header: seq, stamp, frame_id
    fixed(12, "header.seq and stamp");
    string("header.frame_id");
  }
  void end(const char* type) const {
    if (at_ != size_)
      throw std::invalid_argument(std::string(type) + " ends at byte " + std::to_string(at_) + " of its " +
                                  std::to_string(size_) + ": the message is not of that type");
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_, at_ = 0;
};

}  // namespace

void check_serialized_cloud(const std::uint8_t* data, std::size_t size) {
  Walk w(data, size);
  w.header();
  w.fixed(8, "height and width");
  w.array("fields", [](Walk& f) {
    f.string("fields[].name");
    f.fixed(9, "fields[].offset, datatype and count");
  });
  w.fixed(9, "is_bigendian, point_step and row_step");
  w.fixed(w.length("data"), "data");
  w.fixed(1, "is_dense");
  w.end("sensor_msgs/PointCloud2");
}

void check_serialized_odometry(const std::uint8_t* data, std::size_t size) {
  Walk w(data, size);
  w.header();
  w.string("child_frame_id");
  w.fixed(8 * (7 + 36 + 6 + 36), "pose and twist with covariance");
  w.end("nav_msgs/Odometry");
}

void check_serialized_imu(const std::uint8_t* data, std::size_t size) {
  Walk w(data, size);
  w.header();
  w.fixed(8 * (4 + 9 + 3 + 9 + 3 + 9), "orientation, rates, accelerations and covariances");
  w.end("sensor_msgs/Imu");
}

void check_serialized_tf(const std::uint8_t* data, std::size_t size) {
  Walk w(data, size);
  w.array("transforms", [](Walk& t) {
    t.header();
    t.string("transforms[].child_frame_id");
    t.fixed(8 * 7, "transforms[].transform");
  });
  w.end("tf2_msgs/TFMessage");
}

}  // namespace esoc::ros1
