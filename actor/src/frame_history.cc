#include "trackgym/actor/frame_history.h"

#include "trackgym/policy/observation_tensors.h"

namespace trackgym::actor {

FrameHistory::FrameHistory(const policy::ModelConfig& model) : model_(model) {}

void FrameHistory::Reset(const EncodedObservation& first) {
  depth_.clear();
  rgb_.clear();
  for (int i = 0; i < model_.frame_stack; ++i) Push(first);
}

void FrameHistory::Push(const EncodedObservation& o) {
  depth_.push_back(policy::DepthTensor(o.depth.data(), o.height, o.width));
  if (model_.use_rgb) rgb_.push_back(policy::RgbTensor(o.rgb.data(), o.height, o.width));
  while (static_cast<int>(depth_.size()) > model_.frame_stack) depth_.pop_front();
  while (static_cast<int>(rgb_.size()) > model_.frame_stack) rgb_.pop_front();
  vector_ = torch::tensor(o.vector).reshape({1, 1, -1});
}

policy::NetworkInput FrameHistory::Input() const {
  policy::NetworkInput input;
  input.depth = torch::stack(std::vector<torch::Tensor>(depth_.begin(), depth_.end())).unsqueeze(0);
  if (model_.use_rgb) input.rgb = torch::stack(std::vector<torch::Tensor>(rgb_.begin(), rgb_.end())).unsqueeze(0);
  if (model_.use_vector) input.vector = vector_;
  return input;
}

}  // namespace trackgym::actor
