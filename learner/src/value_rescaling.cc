#include "trackgym/learner/value_rescaling.h"

namespace trackgym::learner {

torch::Tensor ValueRescale(const torch::Tensor& x, double epsilon) {
  return torch::sign(x) * (torch::sqrt(torch::abs(x) + 1) - 1) + epsilon * x;
}

torch::Tensor InverseValueRescale(const torch::Tensor& x, double epsilon) {
  if (epsilon == 0) return torch::sign(x) * (torch::square(torch::abs(x) + 1) - 1);
  const torch::Tensor root = torch::sqrt(1 + 4 * epsilon * (torch::abs(x) + 1 + epsilon));
  return torch::sign(x) * (torch::square((root - 1) / (2 * epsilon)) - 1);
}

}  // namespace trackgym::learner
