#include "trackgym/policy/libtorch_settings.h"

// The two ATen headers these need, not <torch/torch.h>.
#include <ATen/Context.h>
#include <ATen/Parallel.h>

namespace trackgym::policy {

void SetComputeThreads(int threads) { at::set_num_threads(threads); }

void SeedWeightInitialisation(uint64_t seed) { at::manual_seed(seed); }

}  // namespace trackgym::policy
