#pragma once
// FrameHistory: the last K encoded observations of an episode as one network
// input for acting (batch 1), converted exactly as the learner converts the
// same frames (trackgym/policy/observation_tensors.h). At an episode start
// the first frame fills the whole stack, as in the stored sequences.
// One thread; O(pixels) per Push().

#include <deque>

#include "trackgym/actor/observation_encoder.h"
#include "trackgym/policy/q_network.h"

namespace trackgym::actor {

class FrameHistory {
 public:
  explicit FrameHistory(const policy::ModelConfig& model);

  void Reset(const EncodedObservation& first);
  void Push(const EncodedObservation& observation);
  // depth [1, K, H, W], rgb [1, K, 3, H, W] (with use_rgb), vector [1, 1, V].
  policy::NetworkInput Input() const;

 private:
  policy::ModelConfig model_;
  std::deque<torch::Tensor> depth_;
  std::deque<torch::Tensor> rgb_;
  torch::Tensor vector_;
};

}  // namespace trackgym::actor
