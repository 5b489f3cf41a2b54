#include "io/pose_pairing.hpp"

#include <cmath>
#include <stdexcept>

namespace esoc {

std::size_t pose_by_index(const PoseIndex& poses, unsigned long long number, const std::string& scan) {
  if (number >= poses.size())
    throw std::runtime_error(scan + ": needs pose " + std::to_string(number) + " but " + poses.path() + " has only " +
                             std::to_string(poses.size()) + " poses");
  return static_cast<std::size_t>(number);
}

std::size_t pose_by_time(const PoseIndex& poses, double time, double tolerance_s, const std::string& scan) {
  const std::size_t n = poses.size();
  auto gap = [&](std::size_t i) { return std::fabs(poses.time(i) - time); };
  std::size_t best = 0;
  if (poses.times_ascending()) {
    std::size_t lo = 0, hi = n;  // the first time >= `time`
    while (lo < hi) {
      const std::size_t mid = lo + (hi - lo) / 2;
      if (poses.time(mid) < time) lo = mid + 1;
      else hi = mid;
    }
    best = lo == n ? n - 1 : lo;
    if (lo > 0 && gap(lo - 1) <= gap(best)) best = lo - 1;
  } else {
    for (std::size_t i = 1; i < n; ++i)
      if (gap(i) < gap(best)) best = i;
  }
  if (n == 0 || !(gap(best) <= tolerance_s))
    throw std::runtime_error(scan + ": no pose in " + poses.path() + " within " + std::to_string(tolerance_s) +
                             " s of its time " + std::to_string(time) +
                             (n == 0 ? std::string() : " (nearest: line " + std::to_string(poses.at(best).line) + ")"));
  return best;
}

}  // namespace esoc
