// The machine figure PoCL's times follow: a cache line handed from one
// core to another and back. PoCL runs a data-parallel kernel's work-groups
// on all cores and a task on whichever core takes it, so a scan's tables
// move between cores' caches; the reference runs on one core. On a virtual
// machine the host may place the two cores near each other or far apart,
// and move them, so each run records the round trip it had.
#include <benchmark/benchmark.h>

#include <atomic>
#include <chrono>
#include <thread>

#if defined(__linux__)
#include <pthread.h>
#include <sched.h>
#endif

#include "esoc_bench.hpp"

namespace esoc::bench {
namespace {

constexpr int kTrips = 100000;

#if defined(__linux__)
bool pin_to(unsigned cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  return pthread_setaffinity_np(pthread_self(), sizeof(set), &set) == 0;
}

// Two threads, one pinned to CPU 0 and one to CPU 1, pass a flag back and
// forth kTrips times; an iteration's time is the mean round trip. The
// benchmark's own thread only waits, so its affinity stays as it was.
void core_to_core(benchmark::State& state) {
  if (std::thread::hardware_concurrency() < 2) {
    state.SkipWithError("one core: no core-to-core trip");
    return;
  }
  for (auto _ : state) {
    alignas(64) std::atomic<int> ball{0};
    std::atomic<bool> pinned_far{true}, pinned_near{true};
    std::chrono::steady_clock::duration took{};
    std::thread far([&] {
      pinned_far = pin_to(1);
      for (int i = 0; i < kTrips; ++i) {
        while (ball.load(std::memory_order_acquire) != 1) {
        }
        ball.store(0, std::memory_order_release);
      }
    });
    std::thread near([&] {
      pinned_near = pin_to(0);
      const auto t0 = std::chrono::steady_clock::now();
      for (int i = 0; i < kTrips; ++i) {
        ball.store(1, std::memory_order_release);
        while (ball.load(std::memory_order_acquire) != 0) {
        }
      }
      took = std::chrono::steady_clock::now() - t0;
    });
    near.join();
    far.join();
    if (!pinned_far || !pinned_near) {
      state.SkipWithError("could not pin threads to CPUs 0 and 1");
      return;
    }
    state.SetIterationTime(std::chrono::duration<double>(took).count() / kTrips);
  }
}
#endif

}  // namespace

void register_machine_benchmarks() {
#if defined(__linux__)
  benchmark::RegisterBenchmark("machine/core_to_core", core_to_core)
      ->UseManualTime()
      ->Iterations(5)
      ->Unit(benchmark::kNanosecond);
#endif
}

}  // namespace esoc::bench
