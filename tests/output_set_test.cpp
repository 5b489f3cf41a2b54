// A run's outputs appear together: all of this run after the commit, all of
// the previous run before it, whatever the moment a process dies.
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "io/atomic_file.hpp"
#include "io/output_set.hpp"
#include "support/support.hpp"
#include "io/text.hpp"

namespace esoc::test {
namespace {

namespace fs = std::filesystem;

std::size_t temporaries(const std::string& dir) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    n += is_temporary_name(name) || name.find(".esoc-journal") != std::string::npos;
  }
  return n;
}

// The previous run's set: map, report, one snapshot.
struct Folder {
  std::string dir, map, report, old_snapshot;
  explicit Folder(const std::string& name)
      : dir(temp_dir(name)), map(dir + "/m.pcd"), report(dir + "/r.json"), old_snapshot(dir + "/map_000001.pcd") {
    for (const auto& p : {map, report, old_snapshot}) std::ofstream(p) << "old";
  }
};

void stage_new_run(OutputSet& set, const Folder& f) {
  set.write(f.map, [](std::ostream& o) { o << "new map"; });
  set.open(f.report) << "new ";
  set.open(f.report + ".2") << "second";  // several open at once
  set.write(f.dir + "/map_000002.pcd", [](std::ostream& o) { o << "new snapshot"; });
  set.remove_at_commit(f.old_snapshot);
}

TEST(OutputSet, CommitMakesEveryOutputVisibleAndRemovesThePreviousRunsExtras) {
  const Folder f("commit");
  {
    OutputSet set(f.map);
    stage_new_run(set, f);
    EXPECT_EQ(read_file(f.map), "old");  // nothing visible before the commit
    set.commit();
  }
  EXPECT_EQ(read_file(f.map), "new map");
  EXPECT_EQ(read_file(f.report), "new ");
  EXPECT_EQ(read_file(f.report + ".2"), "second");
  EXPECT_EQ(read_file(f.dir + "/map_000002.pcd"), "new snapshot");
  EXPECT_FALSE(fs::exists(f.old_snapshot));
  EXPECT_EQ(temporaries(f.dir), 0u);
}

TEST(OutputSet, AnUncommittedSetLeavesThePreviousRunAndNoTemporaries) {
  const Folder f("abandon");
  {
    OutputSet set(f.map);
    stage_new_run(set, f);
  }  // an error unwound the run
  for (const auto& p : {f.map, f.report, f.old_snapshot}) EXPECT_EQ(read_file(p), "old") << p;
  EXPECT_FALSE(fs::exists(f.report + ".2"));
  EXPECT_EQ(temporaries(f.dir), 0u);
}

TEST(OutputSet, ARunKilledAfterItsCommitPointIsFinishedByTheNextOne) {
  const Folder f("killed");
  const pid_t child = ::fork();
  if (child == 0) {
    OutputSet set(f.map);
    stage_new_run(set, f);
    set.write_journal();
    ::_exit(0);  // dies with the journal written and nothing renamed
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_EQ(status, 0);
  EXPECT_EQ(read_file(f.map), "old");
  ASSERT_TRUE(fs::exists(journal_path(f.map)));
  EXPECT_TRUE(recover_outputs(f.map));
  EXPECT_EQ(read_file(f.map), "new map");
  EXPECT_EQ(read_file(f.report), "new ");
  EXPECT_FALSE(fs::exists(f.old_snapshot));
  EXPECT_EQ(temporaries(f.dir), 0u);
  EXPECT_FALSE(recover_outputs(f.map));  // nothing left to do
}

TEST(OutputSet, RecoveryWaitsForAJournalStillHeldByItsRun) {
  const Folder f("held");
  OutputSet set(f.map);
  stage_new_run(set, f);
  set.write_journal();  // this process holds the journal's lock
  try {
    recover_outputs(f.map);
    FAIL() << "recovered a journal its run still holds";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("another esoc-lam run is committing"), std::string::npos) << e.what();
  }
  set.commit();
  EXPECT_EQ(read_file(f.map), "new map");
}

TEST(OutputSet, AJournalThatIsNotOneIsAnErrorNamingIt) {
  const Folder f("bad");
  const std::string journal = journal_path(f.map);
  for (const char* text : {"", "esoc-lam journal 1\nrename\n/a\n", "esoc-lam journal 1\nfly\nend\n"}) {
    std::ofstream(journal) << text;
    try {
      recover_outputs(f.map);
      FAIL() << "accepted '" << text << "'";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(journal + ":"), std::string::npos) << e.what();
    }
    EXPECT_EQ(read_file(f.map), "old");
  }
}

}  // namespace
}  // namespace esoc::test
