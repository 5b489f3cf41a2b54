// Output files appear whole or not at all: written to a temporary file in the
// same directory, then renamed over the target.
#pragma once

#include <functional>
#include <ostream>
#include <string>

namespace esoc {

// Calls `write` with a stream to a temporary file and renames it to `path`
// once everything was written; on any failure removes the temporary file and
// throws naming `path`.
void write_atomically(const std::string& path, const std::function<void(std::ostream&)>& write);

}  // namespace esoc
