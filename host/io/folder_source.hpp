// Scans from a folder (KITTI velodyne/*.bin or PCD files, see sequence.hpp)
// as a ScanSource, in order, each with its paired pose and time.
#pragma once

#include "core/scan_source.hpp"
#include "io/sequence.hpp"

namespace esoc {

class FolderSource final : public ScanSource {
 public:
  // At most `limit` scans (0: all).
  FolderSource(const Sequence& sequence, std::size_t limit = 0);

  std::string describe() const override;
  std::optional<std::size_t> size() const override { return count_; }
  bool next(Scan& scan) override;

 private:
  const Sequence& sequence_;
  std::size_t count_, at_ = 0;
};

}  // namespace esoc
