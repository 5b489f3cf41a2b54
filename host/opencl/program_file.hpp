// Program binaries on disk. `esoc-lam compile` wraps a device's binary in a
// small checked envelope (magic, length, FNV-1a hash), because some runtimes
// abort instead of failing on a truncated binary (PoCL 3.1 asserts). Files
// without the envelope (an .aocx from aoc) are passed to the runtime as they are.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace esoc {

// 64-bit FNV-1a: the envelope's checksum and the program cache's key.
std::uint64_t fnv1a(const unsigned char* p, std::size_t n);

void write_program_file(const std::string& path, const std::vector<unsigned char>& binary);

// The binary to hand to clCreateProgramWithBinary; throws naming the file
// when an enveloped binary is truncated or corrupt.
std::vector<unsigned char> read_program_file(const std::string& path);

}  // namespace esoc
