// Every reader bounds what it reads before it allocates: a file's size
// against the capacity it may fill (from stat), a line against a maximum
// length, a header against a maximum size; the message names the file and
// the limit, and a failed allocation names what was being read.
#include <sys/resource.h>

#include <filesystem>
#include <fstream>

#include "io/text.hpp"
#include "support/support.hpp"

namespace esoc::test {
namespace {

namespace fs = std::filesystem;

// The largest resident set of any command this test has waited for (kB).
long children_peak_kb() {
  rusage usage{};
  ::getrusage(RUSAGE_CHILDREN, &usage);
  return usage.ru_maxrss;
}

TEST(CliBounds, AScanFileOverTheRawCapacityIsRefusedFromItsSizeBeforeItIsRead) {
  const std::string seq = simulated("sim", 3);
  const std::string dir = fs::path(seq).parent_path().string(), bin = seq + "/velodyne/000001.bin";
  ASSERT_EQ(run_cli("map --backend reference --input " + seq + " --out " + dir + "/m.pcd").exit_code, 0);
  fs::remove(seq + "/world.txt");  // evaluate's reference is then the scans themselves
  fs::resize_file(bin, std::uintmax_t{3} << 30);  // 3 GB, sparse: 201 M points of zeros
  for (const std::string& command : {"map --backend reference --input " + seq + " --out " + dir + "/n.pcd",
                                     "evaluate " + dir + "/m.pcd --input " + seq}) {
    const CliResult r = run_cli(command);
    EXPECT_EQ(r.exit_code, 1) << command << ": " << r.output;
    EXPECT_NE(r.output.find(bin + ": 201326592 points exceed the raw capacity of"), std::string::npos)
        << command << ": " << r.output;
  }
  EXPECT_LT(children_peak_kb(), 512 * 1024) << "a command held more than 512 MB";
}

TEST(CliBounds, APcdScanOverTheRawCapacityOrWithAHugeHeaderIsRefusedBeforeItsData) {
  const std::string dir = temp_dir("pcd");
  fs::create_directories(dir + "/seq/scans");
  std::ofstream(dir + "/seq/poses.txt") << "1 0 0 0 0 1 0 0 0 0 1 0\n";
  const std::string scan = dir + "/seq/scans/000000.pcd";
  std::ofstream(scan) << "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 100000000\n"
                         "HEIGHT 1\nPOINTS 100000000\nDATA binary\n";
  fs::resize_file(scan, fs::file_size(scan) + std::uintmax_t{1200} * 1000 * 1000);  // its 1.2 GB of records, sparse
  const std::string map = "map --backend reference --input " + dir + "/seq --out " + dir + "/m.pcd";
  const CliResult over = run_cli(map);
  EXPECT_EQ(over.exit_code, 1) << over.output;
  EXPECT_NE(over.output.find(scan + ":9: POINTS 100000000 exceed the raw capacity"), std::string::npos) << over.output;
  {
    std::ofstream huge(scan, std::ios::trunc);
    huge << "VERSION 0.7\nFIELDS";
    for (int i = 0; i < 2000000; ++i) huge << " f" << i;  // 2 M fields: 16 MB of header
    huge << "\n";
  }
  const CliResult header = run_cli(map);
  EXPECT_EQ(header.exit_code, 1) << header.output;
  EXPECT_NE(header.output.find(scan + ":1: no DATA line in the first 1048576 bytes"), std::string::npos)
      << header.output;
  EXPECT_LT(children_peak_kb(), 512 * 1024) << "a command held more than 512 MB";
}

TEST(CliBounds, ALineLongerThanTheMaximumOrHoldingANulIsRefusedNamingFileAndLine) {
  const std::string seq = simulated("sim", 3);
  const std::string dir = fs::path(seq).parent_path().string();
  const std::string map = "map --backend reference --input " + seq + " --out " + dir + "/m.pcd";
  const std::string poses = read_file(seq + "/poses.txt"), times = read_file(seq + "/times.txt");
  std::ofstream(seq + "/poses.txt") << poses << std::string(kMaxLineBytes + 1, '1') << "\n";
  const CliResult long_line = run_cli(map);
  EXPECT_EQ(long_line.exit_code, 1) << long_line.output;
  EXPECT_NE(long_line.output.find(seq + "/poses.txt:4: a line longer than 65536 bytes"), std::string::npos)
      << long_line.output;
  std::ofstream(seq + "/poses.txt") << poses;
  for (const std::string& bad : {std::string("3.0\0junk\n", 9), std::string(100000, '\0')}) {
    std::ofstream(seq + "/times.txt", std::ios::binary) << times << bad;
    const CliResult nul = run_cli(map);
    EXPECT_EQ(nul.exit_code, 1) << nul.output;
    EXPECT_NE(nul.output.find(seq + "/times.txt:4: a NUL byte at column"), std::string::npos) << nul.output;
  }
  EXPECT_FALSE(fs::exists(dir + "/m.pcd"));
}

TEST(CliBounds, AnAllocationThatFailsIsReportedAsOutOfMemoryNamingTheCapacities) {
  const std::string seq = simulated("sim", 3);
  const std::string dir = fs::path(seq).parent_path().string();
  // Capacities past the memory the process may take (ulimit -v: 256 MB).
  const CliResult r = run_cli("map --backend reference --input " + seq + " --out " + dir +
                                  "/m.pcd --map-capacity 60000000",
                              "ulimit -v 262144;");
  const std::string& out = r.output;
  EXPECT_EQ(r.exit_code, 1) << out;
  EXPECT_NE(out.find("error: out of memory (a capacity flag, --raw-capacity or --map-capacity"), std::string::npos)
      << out;
  EXPECT_FALSE(fs::exists(dir + "/m.pcd"));
}

}  // namespace
}  // namespace esoc::test
