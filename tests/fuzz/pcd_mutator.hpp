// A PCD-aware mutation: the input is split into its header lines (up to
// and including DATA) and its data; one of them is changed: a keyword
// line's values replaced by numbers at the edges (0, 1, sizes near 2^31,
// 2^32, 2^63, a count that disagrees with the data), a field list grown,
// shrunk or retyped, the DATA encoding switched, a line dropped or
// doubled, or the data mutated by libFuzzer. Pure: no I/O.
#pragma once

#include <cstddef>
#include <cstdint>

namespace esoc::fuzz {

using ByteMutator = std::size_t (*)(std::uint8_t* data, std::size_t size, std::size_t max_size);

std::size_t mutate_pcd(std::uint8_t* data, std::size_t size, std::size_t max_size, unsigned int seed,
                       ByteMutator bytes);

}  // namespace esoc::fuzz
