#include "app/progress.hpp"

#include <cstdio>

#include <unistd.h>

namespace esoc::app {

Progress::Progress(std::string what, std::size_t total)
    : what_(std::move(what)), total_(total), enabled_(::isatty(STDERR_FILENO) == 1) {}

void Progress::update(std::size_t done, const std::string& detail) {
  if (enabled_) std::fprintf(stderr, "\r%s %zu/%zu %s\033[K", what_.c_str(), done, total_, detail.c_str());
}

void Progress::done() {
  if (enabled_) std::fputs("\r\033[K", stderr);
}

}  // namespace esoc::app
