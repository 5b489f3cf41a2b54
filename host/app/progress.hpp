// A one-line progress report on stderr, only when stderr is a terminal.
#pragma once

#include <cstddef>
#include <string>

namespace esoc::app {

class Progress {
 public:
  Progress(std::string what, std::size_t total);
  void update(std::size_t done, const std::string& detail);
  void done();

 private:
  std::string what_;
  std::size_t total_;
  bool enabled_;
};

}  // namespace esoc::app
