// What the command line writes to: a path that is not a regular file is
// refused, a symlink is written through, and "-" streams an output alone.
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "io/atomic_file.hpp"
#include "io/poses.hpp"
#include "io/text.hpp"
#include "support/support.hpp"

namespace esoc::test {
namespace {

namespace fs = std::filesystem;

// A listening Unix socket "sock" in `dir`, closed with the test. Bound from
// inside the folder: a socket's address holds at most 107 bytes of path.
struct Socket {
  explicit Socket(const std::string& dir) : fd(::socket(AF_UNIX, SOCK_STREAM, 0)) {
    const fs::path back = fs::current_path();
    fs::current_path(dir);
    sockaddr_un a{};
    a.sun_family = AF_UNIX;
    std::string("sock").copy(a.sun_path, sizeof(a.sun_path) - 1);
    EXPECT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof(a)), 0) << dir;
    fs::current_path(back);
  }
  ~Socket() { ::close(fd); }
  int fd;
};

TEST(CliOutputs, AnOutputThatIsNotARegularFileIsRefusedNamingTheFlagAndWhatItIs) {
  const std::string seq = simulated("sim", 5);
  const std::string dir = fs::path(seq).parent_path().string();
  ASSERT_EQ(run_cli("map --backend reference --input " + seq + " --out " + dir + "/m.pcd").exit_code, 0);
  const std::string fifo = dir + "/fifo", folder = dir + "/folder", socket = dir + "/sock", link = dir + "/null-link";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  fs::create_directory(folder);
  const Socket listening(dir);
  fs::create_symlink("/dev/null", link);
  const std::vector<std::pair<std::string, std::string>> kinds = {
      {"/dev/null", "is a character device"}, {link, "is a character device"}, {fifo, "is a FIFO"},
      {socket, "is a socket"},                {folder, "is a directory"}};
  const std::string map = "map --backend reference --input " + seq + " --out ";
  for (const auto& [path, kind] : kinds) {
    const std::vector<std::pair<std::string, std::string>> commands = {
        {map + path, "--out " + path},
        {map + dir + "/n.pcd --report " + path, "--report " + path},
        {map + dir + "/n.pcd --trajectory " + path, "--trajectory " + path},
        {"evaluate " + dir + "/m.pcd --input " + seq + " --out " + path, "--out " + path},
        {"render " + dir + "/m.pcd --out " + path, "--out " + path},
        {"compile --engine hash --out " + path, "--out " + path}};
    for (const auto& [command, flag] : commands) {
      const CliResult r = run_cli(command);
      EXPECT_EQ(r.exit_code, 2) << command << ": " << r.output;
      EXPECT_NE(r.output.find(flag + ": " + kind), std::string::npos) << command << ": " << r.output;
    }
  }
  EXPECT_EQ(fs::status("/dev/null").type(), fs::file_type::character);
  EXPECT_EQ(fs::status(fifo).type(), fs::file_type::fifo);
  EXPECT_EQ(fs::status(socket).type(), fs::file_type::socket);
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_FALSE(fs::exists(dir + "/n.pcd"));
}

TEST(CliOutputs, ASymlinkedOutputIsWrittenThroughAndStaysALink) {
  const std::string seq = simulated("sim", 5);
  const std::string dir = fs::path(seq).parent_path().string();
  fs::create_directory(dir + "/real");
  fs::create_symlink("real/m.pcd", dir + "/m.pcd");            // relative, its target not there yet
  fs::create_symlink(dir + "/real/r.json", dir + "/r.json");   // absolute
  fs::create_symlink("r.json", dir + "/r2.json");              // a chain
  std::ofstream(dir + "/real/r.json") << "the last run's report";
  const CliResult r = run_cli("map --backend reference --input " + seq + " --out " + dir + "/m.pcd --report " + dir +
                              "/r2.json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* link : {"/m.pcd", "/r.json", "/r2.json"}) EXPECT_TRUE(fs::is_symlink(dir + link)) << link;
  EXPECT_EQ(read_file(dir + "/real/m.pcd").rfind("# .PCD", 0), 0u);
  EXPECT_EQ(nlohmann::json::parse(read_file(dir + "/real/r.json"))["input"], seq);
  for (const auto& e : fs::directory_iterator(dir + "/real"))  // the temporaries were made beside the target
    EXPECT_FALSE(is_temporary_name(e.path().filename().string())) << e.path();
}

TEST(CliOutputs, AReportOnStdoutIsTheReportAloneWithTheSummaryOnStderr) {
  const std::string seq = simulated("sim", 5);
  const std::string dir = fs::path(seq).parent_path().string();
  const CliStreams r = run_cli_streams("map --backend reference --input " + seq + " --out " + dir + "/m.pcd --report - "
                                       "--trajectory " + dir + "/t.txt");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json report = nlohmann::json::parse(r.out);  // nothing else on stdout
  EXPECT_EQ(report["scans"].size(), 5u);
  EXPECT_NE(r.err.find("map: "), std::string::npos) << r.err;
  const CliStreams t = run_cli_streams("map --backend reference --input " + seq + " --out " + dir + "/m.pcd "
                                       "--trajectory -");
  ASSERT_EQ(t.exit_code, 0) << t.err;
  EXPECT_EQ(t.out, read_file(dir + "/t.txt"));
}

TEST(CliOutputs, AFailedRunPrintsNoneOfItsStdoutOutput) {
  const std::string seq = simulated("sim", 5);
  const std::string dir = fs::path(seq).parent_path().string();
  std::ofstream(seq + "/velodyne/000003.bin", std::ios::app) << "xy";  // not whole floats: a bad scan
  const CliStreams r = run_cli_streams("map --backend reference --input " + seq + " --out " + dir + "/m.pcd --report -");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("000003.bin"), std::string::npos) << r.err;
}

TEST(CliOutputs, OnlyTheReportAndTheTrajectoryGoToStdoutAndOnlyOneOfThem) {
  const std::string seq = simulated("sim", 5);
  const std::string dir = fs::path(seq).parent_path().string();
  const std::string map = "map --backend reference --input " + seq;
  for (const auto& [flags, expect] : std::vector<std::pair<std::string, std::string>>{
           {" --out -", "--out -: this output cannot go to stdout"},
           {" --out " + dir + "/m.pcd --report - --trajectory -", "--trajectory -: so is --report -"}}) {
    const CliResult r = run_cli(map + flags);
    EXPECT_EQ(r.exit_code, 2) << flags << ": " << r.output;
    EXPECT_NE(r.output.find(expect), std::string::npos) << flags << ": " << r.output;
  }
  ASSERT_EQ(run_cli(map + " --out " + dir + "/m.pcd").exit_code, 0);
  const CliResult e = run_cli("evaluate " + dir + "/m.pcd --input " + seq + " --out -");
  EXPECT_EQ(e.exit_code, 2) << e.output;
  EXPECT_NE(e.output.find("--out -: this output cannot go to stdout"), std::string::npos) << e.output;
}

}  // namespace
}  // namespace esoc::test
