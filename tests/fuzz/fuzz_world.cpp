// The simulator's world file: read_world.
#include <exception>

#include "fuzz_input.hpp"
#include "io/world_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    esoc::read_world(esoc::fuzz::input_file(".txt", data, size));
  } catch (const std::exception&) {
  }
  return 0;
}
