#pragma once
// ModelConfig and LearningConfig: the Q-network's shape and how it learns
// (the `model` and `learner` sections of a run's YAML). No LibTorch here, so
// any component can read them.

#include <string>
#include <vector>

namespace trackgym::learner {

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

struct LearningConfig {
  // A Table I preset (dqn, double, dueling, double_dueling, dqn_cnn) sets
  // double_q, model.dueling, model.lstm_size > 0, model.use_rgb and
  // model.use_vector; "custom" takes those fields as written.
  std::string algorithm = "double_dueling";
  bool double_q = true;             // online net picks, target net evaluates
  double gamma = 0.99;
  int n_step = 3;                   // n-step targets, cut at episode ends
  int burn_in = 4;                  // steps that only advance the LSTM state
  bool value_rescaling = false;     // R2D2's h(x) = sign(x)(sqrt(|x|+1)−1) + εx
  double rescaling_epsilon = 1e-3;
  double huber_delta = 1.0;
  double learning_rate = 1e-4;
  // The learning rate falls linearly from learning_rate to
  // learning_rate_final over the first learning_rate_decay_updates updates,
  // then stays there; 0: constant. Late updates then move the greedy policy
  // less, so that checkpoints minutes apart agree (docs/results.md).
  double learning_rate_final = 0;
  int64_t learning_rate_decay_updates = 0;
  double adam_epsilon = 1e-3;
  double max_grad_norm = 40.0;
  double priority_eta = 0.9;        // priority = η max|δ| + (1 − η) mean|δ|
  int target_update_period = 1000;  // updates between target-network copies
  // The policy a checkpoint is evaluated and deployed with: an exponential
  // moving average of the online weights, moved this fraction of the way
  // after every update (1/τ updates of memory); 0: the online weights
  // themselves. Averaging takes out the update-to-update noise that flips
  // the greedy action where two Q-values are close. Actors act with the
  // online weights either way.
  double policy_averaging = 0;
  int threads = 2;                  // LibTorch intra-op threads for learning
  // Network passes in "float32", or "bfloat16" (CPU autocast: convolutions,
  // LSTM and linear layers in bfloat16; parameters, optimizer and loss in
  // float32).
  std::string precision = "float32";
  uint64_t seed = 1;                // network initialisation

  template <typename A> void Serialize(A* a) {
    a->Visit("algorithm", &algorithm);
    a->Visit("double_q", &double_q);
    a->Visit("gamma", &gamma);
    a->Visit("n_step", &n_step);
    a->Visit("burn_in", &burn_in);
    a->Visit("value_rescaling", &value_rescaling);
    a->Visit("rescaling_epsilon", &rescaling_epsilon);
    a->Visit("huber_delta", &huber_delta);
    a->Visit("learning_rate", &learning_rate);
    a->Visit("learning_rate_final", &learning_rate_final);
    a->Visit("learning_rate_decay_updates", &learning_rate_decay_updates);
    a->Visit("adam_epsilon", &adam_epsilon);
    a->Visit("max_grad_norm", &max_grad_norm);
    a->Visit("priority_eta", &priority_eta);
    a->Visit("target_update_period", &target_update_period);
    a->Visit("policy_averaging", &policy_averaging);
    a->Visit("threads", &threads);
    a->Visit("precision", &precision);
    a->Visit("seed", &seed);
  }
  // The learning rate of update number `update` (0-based).
  double LearningRateAt(int64_t update) const;
  void Validate() const;
};

// The burn-in steps a sequence of this network has: learning.burn_in with an
// LSTM; 0 without one, which has no state to warm up (every step is learned).
int BurnInSteps(const ModelConfig& model, const LearningConfig& learning);

// Applies `learning->algorithm` (unless "custom") to both sections.
void ApplyAlgorithmPreset(LearningConfig* learning, ModelConfig* model);

// The network's shape in words, e.g. "45x128 depth+rgb+vector(10), conv
// [16,32,32], fc 128, LSTM 128, dueling head, 6 actions", for messages.
std::string NetworkShape(const ModelConfig& model);

// Output height/width of the conv stack for an input of height×width.
std::pair<int, int> ConvOutputSize(const ModelConfig& model);

}  // namespace trackgym::learner
