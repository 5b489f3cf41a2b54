// What every fuzz target shares: the input written to a file (the readers
// are fuzzed through their real entry points, which take paths), in a
// memory file system when there is one, and the rule that a reader may
// refuse any input with an exception but must not crash, hang, leak memory
// out of bounds or allocate without limit (the sanitizers and libFuzzer's
// limits say so).
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

namespace esoc::fuzz {

// This process's file for the input, with extension `ext` (".pcd", ...).
// Where the harness keeps its files: memory when there is a tmpfs.
inline const std::string& scratch_dir() {
  static const std::string dir = std::filesystem::is_directory("/dev/shm") ? "/dev/shm" : "/tmp";
  return dir;
}

// Removed when the process exits.
inline std::string input_file(const char* ext, const std::uint8_t* data, std::size_t size) {
  static const struct Removed {
    std::string path;
    ~Removed() { std::remove(path.c_str()); }
  } file{scratch_dir() + "/esoc-fuzz-" + std::to_string(::getpid()) + ext};
  const std::string& path = file.path;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) std::abort();  // the harness itself is broken
  if (size > 0 && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
  return path;
}

}  // namespace esoc::fuzz
