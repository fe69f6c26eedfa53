#pragma once
// A tiny network and random inputs of the right shapes for policy and
// learner tests.

#include "trackgym/policy/q_network.h"

namespace trackgym::policy::testing {

inline ModelConfig TinyModel() {
  ModelConfig m;
  m.height = 12;
  m.width = 16;
  m.conv_channels = {4, 8};
  m.conv_kernels = {3, 3};
  m.conv_strides = {2, 1};
  m.fc_size = 16;
  m.lstm_size = 8;
  return m;
}

// `observations` observations of each of `b` sequences, with their frame
// history; drawn from torch's global generator (seed it first).
inline NetworkInput RandomInput(const ModelConfig& m, int64_t b, int64_t observations) {
  NetworkInput in;
  const int64_t frames = observations + m.frame_stack - 1;
  in.depth = torch::rand({b, frames, m.height, m.width});
  if (m.use_rgb) in.rgb = torch::rand({b, frames, 3, m.height, m.width});
  if (m.use_vector) in.vector = torch::randn({b, observations, m.vector_dim});
  return in;
}

inline RecurrentState RandomState(const ModelConfig& m, int64_t b) {
  if (m.lstm_size == 0) return {};
  return {0.1 * torch::randn({b, m.lstm_size}), 0.1 * torch::randn({b, m.lstm_size})};
}

}  // namespace trackgym::policy::testing
