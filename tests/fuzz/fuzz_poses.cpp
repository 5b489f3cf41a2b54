// Pose files in each format: the first byte picks auto, KITTI, TUM or CSV;
// the rest is the file. Every pose is read back by its index too, as a
// sequence reads them (PoseIndex::at seeks to where each starts).
#include <exception>

#include "fuzz_input.hpp"
#include "io/poses.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const esoc::PoseFormat formats[] = {esoc::PoseFormat::Auto, esoc::PoseFormat::Kitti, esoc::PoseFormat::Tum,
                                      esoc::PoseFormat::Csv4x4};
  try {
    const esoc::PoseIndex poses =
        esoc::PoseIndex::open(esoc::fuzz::input_file(".txt", data + 1, size - 1), formats[data[0] % 4]);
    for (std::size_t i = 0; i < poses.size(); ++i) poses.at(i);
  } catch (const std::exception&) {
  }
  return 0;
}
