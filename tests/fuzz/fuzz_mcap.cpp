// An MCAP file (ros2/mcap_reader): opened from memory, its channels read
// from the summary or a linear walk, then every message walked, and again
// for the first channel alone (the chunk index's skipping).
#include <exception>

#include "ros2/mcap_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    esoc::ros2::McapReader reader("fuzz.mcap", data, size);
    esoc::ros2::RawMessage m;
    std::size_t bytes = 0;
    while (reader.next(m)) bytes += m.size;
    if (!reader.channels().empty()) {
      reader.start({reader.channels().begin()->first});
      while (reader.next(m)) bytes += m.size;
    }
    (void)bytes;
  } catch (const std::exception&) {
  }
  return 0;
}
