// Output files appear whole or not at all: written to a temporary file in the
// same directory (".NAME.esoc-tmp.PID.N", a name a later run recognises),
// flushed to the disk, renamed over the target, and the directory flushed,
// so that a power cut leaves the old file or the new one, never a torn or a
// lost one.
//
// A run holds a lock (flock) on each of its temporaries while it lives; a
// temporary that nobody holds is stale. The lock is the file's own, so it
// is seen by a run in another PID namespace (two containers writing to one
// volume), where the PID in the name means nothing.
#pragma once

#include <functional>
#include <ostream>
#include <string>

namespace esoc {

// A new temporary file beside `target`, created and locked: the lock goes
// with the object (moved, not copied); the file stays (its owner renames or
// removes it). Throws naming `target` when it cannot be created.
class Temporary {
 public:
  explicit Temporary(const std::string& target);
  ~Temporary();
  Temporary(Temporary&& other) noexcept;
  Temporary& operator=(Temporary&& other) noexcept;
  Temporary(const Temporary&) = delete;
  Temporary& operator=(const Temporary&) = delete;

  const std::string& path() const { return path_; }
  int fd() const { return fd_; }  // open for writing

 private:
  std::string path_;
  int fd_ = -1;
};

// Durable: fsync the file before the rename and the directory after it.
// Fast: rename only (files that are cheap to remake, e.g. simulated scans).
enum class Sync { Durable, Fast };

// Calls `write` with a stream to a temporary file and renames it to `path`
// once everything was written; on any failure removes the temporary file and
// throws naming `path`.
void write_atomically(const std::string& path, const std::function<void(std::ostream&)>& write,
                      Sync sync = Sync::Durable);

// Removes the temporary files of `path` left by runs that were killed (no
// one holds them); returns how many. Those of a running process stay.
std::size_t sweep_stale_temporaries(const std::string& path);
// The same for every file of folder `dir` (snapshots).
std::size_t sweep_stale_temporaries_in(const std::string& dir);

// Whether `name` (a file name, no folder) is a temporary of write_atomically.
bool is_temporary_name(const std::string& name);
// Removes temporary `path` when no run holds it; whether it did.
bool remove_if_stale(const std::string& path);
// The folder holding `path` ("." for a bare name).
std::string folder_of(const std::string& path);
// fsync of a file's data, and of a folder's entries (a rename or a removal in it).
void flush_file(const std::string& path);
void flush_folder(const std::string& dir);

}  // namespace esoc
