// The esoc-lam benchmarks, registered by name (see esoc_bench.cpp), and the
// peers' (peers_bench.cpp, each only when its library was found).
#pragma once

namespace esoc::bench {

void register_pipeline_benchmarks();
void register_peer_benchmarks();  // PCL, OctoMap, the naive baseline

}  // namespace esoc::bench
