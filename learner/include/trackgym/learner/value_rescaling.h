#pragma once
// R2D2's value rescaling h(x) = sign(x)(sqrt(|x| + 1) − 1) + εx and its
// inverse, elementwise. The learner's targets and the actors' initial
// priorities both use it, so the two measure TD errors in the same units.
// Pure functions; any thread.

#include <torch/torch.h>

namespace trackgym::learner {

torch::Tensor ValueRescale(const torch::Tensor& x, double epsilon);
torch::Tensor InverseValueRescale(const torch::Tensor& x, double epsilon);

}  // namespace trackgym::learner
