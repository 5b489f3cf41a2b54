// The outputs a command will write, checked before any work (reliability:
// an output that is an input, two outputs that are one file, a directory,
// or a folder that cannot take a new file is a usage error now, not a lost
// input or a failure at the end of a long run), and the stale temporary
// files of killed runs swept.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace esoc::app {

struct Output {
  std::string flag;  // "out", "report", ...: for the message
  std::string path;
};

// Calls its argument with every input file, one at a time (a folder's
// sequence may hold a million scans: they are not listed in memory).
using InputFiles = std::function<void(const std::function<void(const std::string&)>&)>;
InputFiles input_files(const std::vector<std::string>& paths);

// Throws UsageError naming the flag and the path: an output that is one of
// `inputs` (the same file, by inode) or another output, an output that is a
// directory, or one whose folder is missing or not writable (found by
// creating and removing a file there). Then removes the outputs' stale
// temporaries (io/atomic_file).
void check_outputs(const std::vector<Output>& outputs, const InputFiles& inputs);

// Throws UsageError when `dir` (snapshots are written there) holds one of
// `inputs`.
void check_snapshot_dir(const std::string& dir, const InputFiles& inputs);

}  // namespace esoc::app
