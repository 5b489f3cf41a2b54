// esoc-write-bag: a folder sequence (see io/sequence.hpp) as a ROS 1 bag,
// through tests/ros/bag_writer: float32 clouds with intensity and ring
// fields on /rslidar_points, odometry on /odom at the clouds' stamps (or
// --odom-rate), an identity mount in /tf_static, chunks compressed with
// --compression (none, bz2, lz4). For the scripts that need
// a bag (the RViz picture, the bag-against-folder timing). Scans without a
// time are stamped at 10 Hz; times that start before 1 s (a simulated
// sequence's) are moved 1000 s on: a bag's stamps must be positive.
#include <cstdio>
#include <string>

#include "cli/args.hpp"
#include "bag_writer.hpp"
#include "io/sequence.hpp"

int main(int argc, char** argv) {
  using namespace esoc;
  try {
    cli::Args args(std::vector<std::string>(argv + 1, argv + argc), {});
    const std::string input = args.required("input"), out = args.required("out");
    test::BagWriting w;
    w.odom_rate_hz = args.number("odom-rate", 0);
    w.compression = args.text("compression", "none");
    args.finish();
    const Sequence seq = Sequence::open(input);
    std::vector<test::BagScan> scans;
    for (std::size_t i = 0; i < seq.size(); ++i) {
      const ScanEntry& e = seq.scan(i);
      scans.push_back({e.has_time ? e.time : 1000 + 0.1 * double(i), seq.load(i), e.pose});
    }
    if (scans.empty()) throw std::runtime_error(input + ": no scans");
    if (scans.front().time < 1)
      for (auto& s : scans) s.time += 1000;
    test::write_bag(out, scans, w);
    std::printf("%s: %zu clouds, odometry %s\n", out.c_str(), scans.size(),
                w.odom_rate_hz > 0 ? "at its own rate" : "at the clouds' stamps");
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "esoc-write-bag: %s\n", e.what());
    return 1;
  }
}
