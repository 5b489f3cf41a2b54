// The command line killed at random moments (reliability: outputs as one
// set): whatever the kill interrupts, the next run leaves one whole set.
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <set>

#include "io/atomic_file.hpp"
#include "io/kitti_bin.hpp"
#include "io/output_set.hpp"
#include "io/pcd.hpp"
#include "io/poses.hpp"
#include "support/support.hpp"
#include "io/text.hpp"

namespace esoc::test {
namespace {

namespace fs = std::filesystem;

using Result = CliResult;
Result run(const std::string& args) { return run_cli(args); }


// kill -9 at random moments through two alternating runs (40 and 60 scans)
// writing a map, report, trajectory and snapshots: after what the next run
// does first (finish a committed set, sweep stale temporaries), the files
// are whole, all of one run, that run the last committed one or the killed
// one, and nothing of the killed run is left over.
TEST(Cli, RunsKilledAtRandomMomentsLeaveOneWholeSetAndNoLeftovers) {
  const std::string seq = simulated("sim", 60);
  const std::string dir = fs::path(seq).parent_path().string(), snaps = dir + "/snaps";
  fs::create_directory(snaps);
  const std::string map = dir + "/m.pcd", report = dir + "/r.json", trajectory = dir + "/t.txt";
  auto argv = [&](int scans) {
    return std::vector<std::string>{ESOC_CLI, "map", "--backend", "reference", "--input", seq, "--out", map,
                                    "--report", report, "--trajectory", trajectory, "--max-scans",
                                    std::to_string(scans), "--snapshot-every", "1", "--snapshot-dir", snaps};
  };
  auto start = [](const std::vector<std::string>& a) {
    const pid_t pid = ::fork();
    if (pid == 0) {
      const int null = ::open("/dev/null", O_WRONLY);
      ::dup2(null, 1), ::dup2(null, 2);
      std::vector<char*> args;
      for (const auto& x : a) args.push_back(const_cast<char*>(x.c_str()));
      args.push_back(nullptr);
      ::execv(args[0], args.data());
      ::_exit(127);
    }
    return pid;
  };
  // What is on disk: file name (snapshots as snaps/NAME) -> bytes.
  auto files = [&] {
    std::map<std::string, std::string> out;
    for (const std::string& p : {map, report, trajectory})
      if (fs::exists(p)) out[fs::path(p).filename().string()] = read_file(p);
    for (const auto& e : fs::directory_iterator(snaps)) out["snaps/" + e.path().filename().string()] = read_file(e.path().string());
    return out;
  };
  // The two runs' sets, each made whole once; the report's latencies differ run to run, its scans do not.
  std::map<int, std::map<std::string, std::string>> sets;
  double slowest_s = 0;
  for (const int scans : {40, 60}) {
    const auto t0 = std::chrono::steady_clock::now();
    int status = 0;
    ::waitpid(start(argv(scans)), &status, 0);
    ASSERT_EQ(status, 0);
    slowest_s = std::max(slowest_s, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    sets[scans] = files();
  }
  for (const auto& e : fs::directory_iterator(snaps)) fs::remove(e.path());
  for (const std::string& p : {map, report, trajectory}) fs::remove(p);
  auto report_scans = [](const std::string& text) {
    return nlohmann::json::parse(text).at("totals").at("scans").get<int>();  // throws when torn
  };
  // Which run the files on disk are all of (0: none yet); -1 mixed, -2 torn.
  auto set_on_disk = [&]() -> int {
    const auto now = files();
    if (now.empty()) return 0;
    try {
      if (now.count("r.json")) report_scans(now.at("r.json"));
      for (const auto& [name, bytes] : now)
        if (name.size() > 4 && name.compare(name.size() - 4, 4, ".pcd") == 0) read_pcd(dir + "/" + name);
    } catch (const std::exception&) {
      return -2;
    }
    for (const auto& [scans, set] : sets) {
      bool same = now.size() == set.size();
      for (const auto& [name, bytes] : set)
        same = same && now.count(name) &&
               (name == "r.json" ? report_scans(now.at(name)) == scans : now.at(name) == bytes);
      if (same) return scans;
    }
    return -1;
  };
  // For a failure's message: how the files on disk differ from run `scans`'s set.
  auto difference = [&](int scans) {
    const auto now = files();
    const auto& set = sets.at(scans);
    std::string d;
    for (const auto& [name, bytes] : set)
      if (!now.count(name)) d += " missing " + name + ";";
      else if (name != "r.json" && now.at(name) != bytes) d += " differs " + name + ";";
    for (const auto& [name, bytes] : now)
      if (!set.count(name)) d += " extra " + name + ";";
    return d;
  };
  auto leftovers = [&] {
    std::size_t n = 0;
    for (const std::string& d : {dir, snaps})
      for (const auto& e : fs::directory_iterator(d)) {
        const std::string name = e.path().filename().string();
        n += is_temporary_name(name) || name.find(".esoc-journal") != std::string::npos;
      }
    return n;
  };
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> at(0, 1.2 * slowest_s);
  int last = 0, torn = 0, mixed = 0, unexpected = 0, journals = 0, whole_runs = 0;
  std::size_t left = 0;
  std::string first_mixed;  // the first mixed state, against the killed run's set
  const int kills = 100;
  for (int kill = 0; kill < kills; ++kill) {
    const int scans = kill % 2 ? 60 : 40;
    const pid_t pid = start(argv(scans));
    ::usleep(static_cast<useconds_t>(at(rng) * 1e6));
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    whole_runs += WIFEXITED(status) && WEXITSTATUS(status) == 0;
    journals += fs::exists(journal_path(map));
    // What the next run does before its own work (cmd_map).
    recover_outputs(map);
    for (const std::string& p : {map, report, trajectory, journal_path(map)}) sweep_stale_temporaries(p);
    sweep_stale_temporaries_in(snaps);
    const int now = set_on_disk();
    torn += now == -2;
    mixed += now == -1;
    if (now == -1 && first_mixed.empty())
      first_mixed = "kill " + std::to_string(kill) + " (" + std::to_string(scans) + " scans):" + difference(scans);
    unexpected += now >= 0 && now != last && now != scans;  // neither the previous set nor the killed run's
    left += leftovers();
    if (now >= 0) last = now;
  }
  std::printf("[ kills ] %d kills (%d after the run had ended, %d after the commit point): torn %d, mixed %d, "
              "other than the previous or the killed run's %d, leftovers %zu\n",
              kills, whole_runs, journals, torn, mixed, unexpected, left);
  EXPECT_EQ(torn, 0);
  EXPECT_EQ(mixed, 0) << first_mixed;
  EXPECT_EQ(unexpected, 0);
  EXPECT_EQ(left, 0u);
  const Result r = run("map --backend reference --input " + seq + " --out " + map + " --report " + report +
                       " --trajectory " + trajectory + " --max-scans 60 --snapshot-every 1 --snapshot-dir " + snaps);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(set_on_disk(), 60) << difference(60);
  EXPECT_EQ(leftovers(), 0u);
}

// SIGTERM, SIGINT and SIGHUP in the middle of a run: it stops at its next
// scan with status 128+N, its temporaries gone and the last committed set
// as it was.
TEST(Cli, TermIntAndHupEndARunCleanlyLeavingTheLastSet) {
  const std::string seq = simulated("sim", 300);
  const std::string dir = fs::path(seq).parent_path().string(), snaps = dir + "/snaps";
  fs::create_directory(snaps);
  const std::string map = dir + "/m.pcd", report = dir + "/r.json";
  const std::string outputs = " --engine hash --backend reference --input " + seq + " --out " + map + " --report " +
                              report + " --snapshot-every 1 --snapshot-dir " + snaps;
  ASSERT_EQ(run("map" + outputs + " --max-scans 3").exit_code, 0);
  const std::string map_bytes = read_file(map), report_bytes = read_file(report);
  auto temporaries = [&] {
    std::size_t n = 0;
    for (const std::string& d : {dir, snaps})
      for (const auto& e : fs::directory_iterator(d)) n += is_temporary_name(e.path().filename().string());
    return n;
  };
  for (const int signal : {SIGTERM, SIGINT, SIGHUP}) {
    const pid_t pid = ::fork();
    if (pid == 0) {
      const int null = ::open("/dev/null", O_WRONLY);
      ::dup2(null, 1), ::dup2(null, 2);
      ::execl("/bin/sh", "sh", "-c", (std::string("exec ") + ESOC_CLI + " map" + outputs).c_str(), nullptr);
      ::_exit(127);
    }
    // A snapshot's temporary: the run is at its scans (the probes that check
    // the outputs' folders before any work are named otherwise).
    auto snapshots_staged = [&] {
      for (const auto& e : fs::directory_iterator(snaps))
        if (e.path().filename().string().rfind(".map_", 0) == 0) return true;
      return false;
    };
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (!snapshots_staged() && std::chrono::steady_clock::now() < end) ::usleep(1000);
    ASSERT_TRUE(snapshots_staged()) << "the run staged no snapshot within 120 s";
    ::kill(pid, signal);
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFEXITED(status)) << strsignal(signal) << ": ended by a signal";
    EXPECT_EQ(WEXITSTATUS(status), 128 + signal) << strsignal(signal);
    EXPECT_EQ(temporaries(), 0u) << strsignal(signal);
    EXPECT_EQ(read_file(map), map_bytes) << strsignal(signal);
    EXPECT_EQ(read_file(report), report_bytes) << strsignal(signal);
  }
}

}  // namespace
}  // namespace esoc::test
