#pragma once
// ModelConfig: the Q-network's shape (the `model` section of a run's YAML),
// shared by the actors that act with the network and the learner that trains
// it. No LibTorch here, so any component can read it.

#include <string>
#include <utility>
#include <vector>

namespace trackgym::policy {

// The paper's Fig. 5 network: a depth-stack CNN branch and an RGB-stack CNN
// branch, concatenated with the vector input, a fully connected layer, an
// LSTM, and a dueling head (eq. 7, advantages centred per sample).
struct ModelConfig {
  int height = 45;        // input frames; 90×256 is the paper's resolution
  int width = 128;
  int frame_stack = 4;    // frames per branch input
  bool use_rgb = true;    // false: depth branch only (the DQN_CNN baseline)
  bool use_vector = true; // velocity, distance to target, geofence distances
  int vector_dim = 10;
  // The vector input is divided by these before the network sees it, so that
  // speeds (m/s) and distances (up to hundreds of m) arrive at similar scales:
  // velocity ×3, distance to target, geofence x−min, max−x, y−min, max−y,
  // altitude, ceiling − altitude. Empty: no scaling.
  std::vector<double> vector_scale{2, 2, 2, 20, 100, 100, 100, 100, 10, 100};
  // One entry per conv layer of each branch (Nature DQN by default).
  std::vector<int> conv_channels{32, 64, 64};
  std::vector<int> conv_kernels{8, 4, 3};
  std::vector<int> conv_strides{4, 2, 1};
  int fc_size = 256;
  int lstm_size = 256;    // 0: no LSTM (fully connected into the head)
  bool dueling = true;
  int num_actions = 6;

  template <typename A> void Serialize(A* a) {
    a->Visit("height", &height);
    a->Visit("width", &width);
    a->Visit("frame_stack", &frame_stack);
    a->Visit("use_rgb", &use_rgb);
    a->Visit("use_vector", &use_vector);
    a->Visit("vector_dim", &vector_dim);
    a->Visit("vector_scale", &vector_scale);
    a->Visit("conv_channels", &conv_channels);
    a->Visit("conv_kernels", &conv_kernels);
    a->Visit("conv_strides", &conv_strides);
    a->Visit("fc_size", &fc_size);
    a->Visit("lstm_size", &lstm_size);
    a->Visit("dueling", &dueling);
    a->Visit("num_actions", &num_actions);
  }
  void Validate() const;
};

// The network's shape in words, e.g. "45x128 depth+rgb+vector(10), conv
// [16,32,32], fc 128, LSTM 128, dueling head, 6 actions", for messages.
std::string NetworkShape(const ModelConfig& model);

// Output height/width of the conv stack for an input of height×width.
std::pair<int, int> ConvOutputSize(const ModelConfig& model);

}  // namespace trackgym::policy
