// Overflow-checked size arithmetic for the readers: a count or size taken
// from a file's header must never wrap (a wrapped size passes a length check
// and then reads or writes out of bounds).
#pragma once

#include <cstddef>

namespace esoc {

// a * b into *out; false when it does not fit in size_t.
inline bool checked_mul(std::size_t a, std::size_t b, std::size_t* out) { return !__builtin_mul_overflow(a, b, out); }

// a + b into *out; false when it does not fit in size_t.
inline bool checked_add(std::size_t a, std::size_t b, std::size_t* out) { return !__builtin_add_overflow(a, b, out); }

}  // namespace esoc
