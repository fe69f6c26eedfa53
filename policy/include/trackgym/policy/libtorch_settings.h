#pragma once
// The process-wide LibTorch settings a main makes before it builds a network,
// so that the mains include no LibTorch header (those headers are most of a
// build's compile time). Call from the main thread, before any network exists.

#include <cstdint>

namespace trackgym::policy {

// Intra-op threads of every network pass in this process (torch::set_num_threads).
void SetComputeThreads(int threads);

// Seeds LibTorch's default generator, which initialises networks' weights:
// the same seed gives the same initial network.
void SeedWeightInitialisation(uint64_t seed);

}  // namespace trackgym::policy
