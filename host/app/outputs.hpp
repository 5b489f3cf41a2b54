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

#include "io/output_set.hpp"

namespace esoc::app {

struct Output {
  std::string flag;  // "out", "report", ...: for the message
  std::string path;
};

// Where output `path` of flag `flag` is written: the path itself, or for a
// symlink the file it finally names (written through: the link stays and
// its target is replaced whole, as a regular output is). Throws UsageError
// naming the flag when that exists and is not a regular file (a device, a
// FIFO, a socket, a folder: a run would replace it with a file), or when
// the links loop. `stream`: "-" is taken as stdout and returned as it is.
// An empty path (the output not asked for) is returned as it is.
enum class Stream { Refused, Allowed };
std::string output_path(const std::string& flag, const std::string& path, Stream stream = Stream::Refused);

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
