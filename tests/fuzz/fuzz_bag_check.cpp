// The bag's record structure alone (ros/bag_check), without rosbag behind
// it: the check that stands between a bag's bytes and rosbag_storage, at
// the speed of the check (fuzz_bag, the whole reader, pays rosbag's plugin
// look-up for every input).
#include <exception>

#include "ros/bag_check.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    esoc::ros1::check_bag(esoc::fuzz::input_file(".bag", data, size));
  } catch (const std::exception&) {
  }
  return 0;
}
