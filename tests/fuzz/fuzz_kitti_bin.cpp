// KITTI .bin scans: read_kitti_bin.
#include <exception>

#include "fuzz_input.hpp"
#include "io/kitti_bin.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    esoc::read_kitti_bin(esoc::fuzz::input_file(".bin", data, size));
  } catch (const std::exception&) {
  }
  return 0;
}
