// Nearest-neighbour distances to a point cloud, on nanoflann's k-d tree.
#pragma once

#include <memory>
#include <vector>

namespace esoc::eval {

class Nearest {
 public:
  explicit Nearest(const std::vector<float>& xyz);  // packed xyz; kept by reference
  ~Nearest();
  Nearest(const Nearest&) = delete;
  Nearest& operator=(const Nearest&) = delete;

  std::size_t size() const;
  // Distance from (x, y, z) to the nearest point; the second nearest with
  // `skip_self` (for spacing within the cloud itself).
  double distance(float x, float y, float z, bool skip_self = false) const;

 private:
  struct Index;
  std::unique_ptr<Index> index_;
};

}  // namespace esoc::eval
