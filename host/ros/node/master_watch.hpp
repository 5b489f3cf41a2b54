// roscpp registers a node's topics and services with the master once, when
// they are made. A master that restarts (roscore killed and started again)
// knows none of them: a new publisher never reaches the node's
// subscriptions, a new subscriber never finds its publications, its service
// cannot be looked up. The watch asks the master for its process id every
// second; when a different master answers, it registers every subscription
// and publication of this node again through the master API (connections
// already made stay up), tells the node's own subscriptions about the
// publishers that master lists (the slave API's publisherUpdate, sent to
// itself), and calls `readvertise` for the services (ROS wiki: Master and
// Slave APIs).
#pragma once

#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

namespace esoc::ros1 {

class MasterWatch {
 public:
  explicit MasterWatch(std::function<void()> readvertise);
  ~MasterWatch();  // stops the thread
  MasterWatch(const MasterWatch&) = delete;
  MasterWatch& operator=(const MasterWatch&) = delete;

  std::size_t reconnections() const { return reconnections_; }

 private:
  void run();
  void register_again();

  std::function<void()> readvertise_;
  std::atomic<std::size_t> reconnections_{0};
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace esoc::ros1
