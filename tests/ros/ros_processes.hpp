// The ROS processes a live test starts and stops itself: a master on
// 127.0.0.1 at a free port, the node, rosbag play. Each runs in its own
// process group, its output in a log file; every wait has a deadline.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace esoc::test {

// A TCP port on 127.0.0.1 that nothing listens on now.
int free_port();

class Process {
 public:
  // Starts `argv` with `env` added to this process's environment.
  Process(const std::vector<std::string>& argv, const std::vector<std::string>& env, const std::string& log);
  ~Process();  // stops it
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;

  bool running();
  // Waits up to `seconds` for it to exit; its exit code, or -1 when it did not.
  int wait(double seconds);
  // SIGINT, then SIGKILL after `grace_s`.
  void stop(double grace_s = 5);
  const std::string& log() const { return log_; }

 private:
  pid_t pid_ = -1;
  int status_ = -1;
  std::string log_;
};

}  // namespace esoc::test
