// Program binaries on disk. `esoc-lam compile` wraps a device's binary in a
// small checked envelope (magic, length, FNV-1a hash), because some runtimes
// abort instead of failing on a truncated binary (PoCL 3.1 asserts). Files
// without the envelope (an .aocx from aoc) are passed to the runtime as they are.
#pragma once

#include <string>
#include <vector>

namespace esoc {

void write_program_file(const std::string& path, const std::vector<unsigned char>& binary);

// The binary to hand to clCreateProgramWithBinary; throws naming the file
// when an enveloped binary is truncated or corrupt.
std::vector<unsigned char> read_program_file(const std::string& path);

}  // namespace esoc
