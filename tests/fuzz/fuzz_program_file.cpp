// The program-binary envelope (esoc-lam compile's files): read_program_file.
#include <exception>

#include "fuzz_input.hpp"
#include "opencl/program_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    esoc::read_program_file(esoc::fuzz::input_file(".bin", data, size));
  } catch (const std::exception&) {
  }
  return 0;
}
