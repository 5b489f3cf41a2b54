#include "eval/nearest.hpp"

#include <cmath>
#include <limits>

#include <nanoflann.hpp>

namespace esoc::eval {
namespace {

struct Cloud {
  const std::vector<float>& xyz;
  std::size_t kdtree_get_point_count() const { return xyz.size() / 3; }
  float kdtree_get_pt(std::size_t i, std::size_t dim) const { return xyz[3 * i + dim]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, Cloud>, Cloud, 3, std::size_t>;

}  // namespace

struct Nearest::Index {
  explicit Index(const std::vector<float>& xyz) : cloud{xyz}, tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {}
  Cloud cloud;
  Tree tree;
};

Nearest::Nearest(const std::vector<float>& xyz) : index_(std::make_unique<Index>(xyz)) {}
Nearest::~Nearest() = default;

std::size_t Nearest::size() const { return index_->cloud.kdtree_get_point_count(); }

double Nearest::distance(float x, float y, float z, bool skip_self) const {
  const std::size_t k = skip_self ? 2 : 1;
  if (size() < k) return std::numeric_limits<double>::infinity();
  const float q[3] = {x, y, z};
  std::size_t idx[2];
  float d2[2];
  const std::size_t found = index_->tree.knnSearch(q, k, idx, d2);
  if (found < k) return std::numeric_limits<double>::infinity();
  return std::sqrt(static_cast<double>(d2[k - 1]));
}

}  // namespace esoc::eval
