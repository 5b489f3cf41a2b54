// PCD files (every encoding): read_pcd, through a structure-aware mutator
// that edits the header's keyword lines as well as libFuzzer's byte
// mutations (plain byte flips rarely keep a header parseable enough to
// reach the data readers).
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "fuzz_input.hpp"
#include "io/pcd.hpp"
#include "pcd_mutator.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = esoc::fuzz::input_file(".pcd", data, size);
  try {
    esoc::read_pcd(path);
  } catch (const std::exception&) {
  }
  return 0;
}

extern "C" std::size_t LLVMFuzzerMutate(std::uint8_t* data, std::size_t size, std::size_t max_size);

extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size, std::size_t max_size,
                                               unsigned int seed) {
  return esoc::fuzz::mutate_pcd(data, size, max_size, seed, LLVMFuzzerMutate);
}
