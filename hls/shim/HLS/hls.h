// A g++ stand-in for the Intel HLS Compiler's HLS/hls.h, enough for the
// esoc-lam components to compile and run as plain C++ when i++ is absent.
// Streams are FIFOs (reading an empty one is a testbench bug and throws);
// mm_master is a bounds-checked view of host memory; the interface macros
// vanish. With i++ the real header is used instead (hls/CMakeLists.txt).
#pragma once

#ifdef __INTELFPGA_COMPILER__
#error "the shim is for g++ only: i++ brings its own HLS/hls.h"
#endif

#include <cstddef>
#include <deque>
#include <stdexcept>
#include <string>

#define component
#define hls_avalon_slave_component
#define hls_avalon_slave_register_argument
#define hls_stable_argument

namespace ihc {

template <int N> struct aspace {};
template <int N> struct awidth {};
template <int N> struct dwidth {};
template <int N> struct latency {};
template <int N> struct maxburst {};
template <int N> struct align {};

// Both stream ends are one FIFO here; the testbench writes a stream_in and
// reads a stream_out, the component the other way round.
template <class T>
class fifo {
 public:
  void write(const T& v) { items_.push_back(v); }
  T read() {
    if (items_.empty()) throw std::logic_error("HLS shim: read from an empty stream");
    T v = items_.front();
    items_.pop_front();
    return v;
  }
  std::size_t size() const { return items_.size(); }

 private:
  std::deque<T> items_;
};

template <class T>
class stream_in : public fifo<T> {};
template <class T>
class stream_out : public fifo<T> {};

template <class T, class... Interface>
class mm_master {
 public:
  mm_master(T* data, int size_bytes, bool = false) : data_(data), size_(size_bytes / int(sizeof(T))) {}
  T& operator[](int i) {
    if (i < 0 || i >= size_) throw std::out_of_range("HLS shim: mm_master index " + std::to_string(i));
    return data_[i];
  }

 private:
  T* data_;
  int size_;
};

}  // namespace ihc
