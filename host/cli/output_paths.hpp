// The outputs a command will write, checked before any work (reliability:
// an output that is an input, two outputs that are one file, a directory,
// or a folder that cannot take a new file is a usage error now, not a lost
// input or a failure at the end of a long run), and the stale temporary
// files of killed runs swept.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace esoc::cli {

struct Output {
  std::string flag;  // "out", "report", ...: for the message
  std::string path;
};

// Throws UsageError naming the flag and the path: an output equal to one of
// `inputs` (same file, by path or by inode) or to another output, an output
// that is a directory, or one whose folder is missing or not writable (found
// by creating and removing a file there). Then removes the outputs' stale
// temporaries (io/atomic_file).
void check_outputs(const std::vector<Output>& outputs, const std::vector<std::string>& inputs);

// Throws UsageError when `dir` (snapshots are written there) holds one of
// `inputs`.
void check_snapshot_dir(const std::string& dir, const std::vector<std::string>& inputs);

}  // namespace esoc::cli
