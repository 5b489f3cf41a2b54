// The output files of one run appear together or not at all: after a crash
// at any moment, the map, report, trajectory and snapshots on disk are all
// of this run or all of the previous one.
//
// Each output is written to a temporary beside its target (atomic_file's
// ".NAME.esoc-tmp.PID.N"), streamed while the run goes on. commit() flushes
// the temporaries and their folders to the disk, then writes a journal
// (".MAP.esoc-journal" beside the first output) listing every rename and
// removal and renames it into place: that rename is the commit point. Then
// it applies the journal, flushes the folders and deletes the journal.
// Killed before the commit point: the temporaries are stale and swept by the
// next run; after it: the next run (recover_outputs) finishes the renames.
// An output named kStdout is held in memory and written to stdout once the
// files are in place: a failed run prints none of it.
#pragma once

#include <fstream>
#include <functional>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "io/atomic_file.hpp"

namespace esoc {

// The output name that stands for stdout.
constexpr const char* kStdout = "-";

class OutputSet {
 public:
  // `first`: the output beside which the journal is kept (the map).
  explicit OutputSet(std::string first);
  ~OutputSet();  // uncommitted: removes every temporary
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  // A stream to the temporary of `path`, open until close(path) or commit.
  std::ostream& open(const std::string& path);
  // Flushes and closes it; throws naming `path` when the write failed.
  void close(const std::string& path);
  // open + `write` + close.
  void write(const std::string& path, const std::function<void(std::ostream&)>& write);
  // `path` (a previous run's file that this run does not make) goes at commit.
  void remove_at_commit(const std::string& path);

  // Makes every output visible, as one step.
  void commit();
  // commit's first half, up to and including the commit point (for tests of
  // a run killed right after it).
  void write_journal();

 private:
  struct Staged {
    std::string target;
    Temporary temporary;  // held until the set goes: a live run's, to another run's sweep
    std::unique_ptr<std::ofstream> out;  // null once closed
  };
  Staged& find(const std::string& path);
  void close(Staged& s);
  std::string journal_;
  std::vector<Staged> staged_;
  std::unique_ptr<std::ostringstream> stdout_;  // the kStdout output, when there is one
  std::vector<std::string> removals_;
  std::optional<Temporary> journal_lock_;  // the journal, locked while this run applies it
  bool journaled_ = false, committed_ = false;
};

// Finishes the commit of a run killed after its commit point, if the journal
// beside `first` says there was one; returns whether it did. Throws naming
// the journal when it is not one, or when its run still holds it.
bool recover_outputs(const std::string& first);

// The journal's path for `first`.
std::string journal_path(const std::string& first);

}  // namespace esoc
