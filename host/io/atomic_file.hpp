// Output files appear whole or not at all: written to a temporary file in the
// same directory (".NAME.esoc-tmp.PID.N", a name a later run recognises),
// flushed to the disk, renamed over the target, and the directory flushed,
// so that a power cut leaves the old file or the new one, never a torn or a
// lost one.
#pragma once

#include <functional>
#include <ostream>
#include <string>

namespace esoc {

// Durable: fsync the file before the rename and the directory after it.
// Fast: rename only (files that are cheap to remake, e.g. simulated scans).
enum class Sync { Durable, Fast };

// Calls `write` with a stream to a temporary file and renames it to `path`
// once everything was written; on any failure removes the temporary file and
// throws naming `path`.
void write_atomically(const std::string& path, const std::function<void(std::ostream&)>& write,
                      Sync sync = Sync::Durable);

// Removes the temporary files of `path` left by runs that were killed (their
// process is gone); returns how many. Those of a running process stay.
std::size_t sweep_stale_temporaries(const std::string& path);
// The same for every file of folder `dir` (snapshots).
std::size_t sweep_stale_temporaries_in(const std::string& dir);

// Whether `name` (a file name, no folder) is a temporary of write_atomically.
bool is_temporary_name(const std::string& name);
// Whether it is one whose process is gone.
bool temporary_is_stale(const std::string& name);

// A new temporary name beside `path` (".NAME.esoc-tmp.PID.N").
std::string temporary_for(const std::string& path);
// The folder holding `path` ("." for a bare name).
std::string folder_of(const std::string& path);
// fsync of a file's data, and of a folder's entries (a rename or a removal in it).
void flush_file(const std::string& path);
void flush_folder(const std::string& dir);

}  // namespace esoc
