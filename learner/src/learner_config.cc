#include "trackgym/learner/learner_config.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "trackgym/common/config_error.h"

namespace trackgym::learner {

namespace {
std::string Str(double v) { return std::to_string(v); }
}  // namespace

std::pair<int, int> ConvOutputSize(const ModelConfig& m) {
  int h = m.height, w = m.width;
  for (size_t i = 0; i < m.conv_kernels.size(); ++i) {
    h = (h - m.conv_kernels[i]) / m.conv_strides[i] + 1;
    w = (w - m.conv_kernels[i]) / m.conv_strides[i] + 1;
  }
  return {h, w};
}

std::string NetworkShape(const ModelConfig& m) {
  std::string conv;
  for (int c : m.conv_channels) conv += (conv.empty() ? "" : ",") + std::to_string(c);
  std::string inputs = "depth";
  if (m.use_rgb) inputs += "+rgb";
  if (m.use_vector) inputs += "+vector(" + std::to_string(m.vector_dim) + ")";
  return std::to_string(m.height) + "x" + std::to_string(m.width) + " " + inputs + ", " +
         std::to_string(m.frame_stack) + " frames, conv [" + conv + "], fc " + std::to_string(m.fc_size) +
         (m.lstm_size > 0 ? ", LSTM " + std::to_string(m.lstm_size) : ", no LSTM") +
         (m.dueling ? ", dueling head, " : ", plain head, ") + std::to_string(m.num_actions) + " actions";
}

void ModelConfig::Validate() const {
  ConfigCheck(height >= 4 && height <= 2048, "height", std::to_string(height), "must be in [4, 2048]");
  ConfigCheck(width >= 4 && width <= 2048, "width", std::to_string(width), "must be in [4, 2048]");
  ConfigCheck(frame_stack >= 1 && frame_stack <= 16, "frame_stack", std::to_string(frame_stack),
              "must be in [1, 16]");
  ConfigCheck(vector_dim >= 1, "vector_dim", std::to_string(vector_dim), "must be >= 1");
  ConfigCheck(vector_scale.empty() || vector_scale.size() == static_cast<size_t>(vector_dim), "vector_scale",
              std::to_string(vector_scale.size()) + " entries", "needs vector_dim entries (or none)");
  for (double s : vector_scale) ConfigCheck(s > 0, "vector_scale", Str(s), "entries must be > 0");
  ConfigCheck(!conv_channels.empty(), "conv_channels", "[]", "needs at least one conv layer");
  ConfigCheck(conv_kernels.size() == conv_channels.size(), "conv_kernels",
              std::to_string(conv_kernels.size()) + " entries", "needs one entry per conv_channels entry");
  ConfigCheck(conv_strides.size() == conv_channels.size(), "conv_strides",
              std::to_string(conv_strides.size()) + " entries", "needs one entry per conv_channels entry");
  for (size_t i = 0; i < conv_channels.size(); ++i) {
    ConfigCheck(conv_channels[i] > 0, "conv_channels", std::to_string(conv_channels[i]), "must be > 0");
    ConfigCheck(conv_kernels[i] > 0, "conv_kernels", std::to_string(conv_kernels[i]), "must be > 0");
    ConfigCheck(conv_strides[i] > 0, "conv_strides", std::to_string(conv_strides[i]), "must be > 0");
  }
  const auto [h, w] = ConvOutputSize(*this);
  ConfigCheck(h >= 1 && w >= 1, "conv_kernels", std::to_string(height) + "x" + std::to_string(width),
              "the conv stack shrinks this input to nothing");
  ConfigCheck(fc_size > 0, "fc_size", std::to_string(fc_size), "must be > 0");
  ConfigCheck(lstm_size >= 0, "lstm_size", std::to_string(lstm_size), "must be >= 0 (0: no LSTM)");
  ConfigCheck(num_actions >= 2, "num_actions", std::to_string(num_actions), "must be >= 2");
}

void LearningConfig::Validate() const {
  static const char* kAlgorithms[] = {"dqn", "double", "dueling", "double_dueling", "dqn_cnn", "custom"};
  bool known = false;
  for (const char* a : kAlgorithms) known = known || algorithm == a;
  ConfigCheck(known, "algorithm", algorithm,
              "must be one of dqn, double, dueling, double_dueling, dqn_cnn, custom");
  ConfigCheck(gamma > 0 && gamma <= 1, "gamma", Str(gamma), "must be in (0, 1]");
  ConfigCheck(n_step >= 1 && n_step <= 100, "n_step", std::to_string(n_step), "must be in [1, 100]");
  ConfigCheck(burn_in >= 0, "burn_in", std::to_string(burn_in), "must be >= 0");
  ConfigCheck(rescaling_epsilon >= 0, "rescaling_epsilon", Str(rescaling_epsilon), "must be >= 0");
  ConfigCheck(huber_delta > 0, "huber_delta", Str(huber_delta), "must be > 0");
  ConfigCheck(learning_rate > 0 && learning_rate < 1, "learning_rate", Str(learning_rate), "must be in (0, 1)");
  ConfigCheck(learning_rate_decay_updates >= 0, "learning_rate_decay_updates",
              std::to_string(learning_rate_decay_updates), "must be >= 0 (0: constant learning rate)");
  if (learning_rate_decay_updates > 0) {
    ConfigCheck(learning_rate_final > 0 && learning_rate_final <= learning_rate, "learning_rate_final",
                Str(learning_rate_final), "must be in (0, learning_rate] when learning_rate_decay_updates is set");
  }
  ConfigCheck(precision == "float32" || precision == "bfloat16", "precision", precision,
              "must be float32 or bfloat16");
  ConfigCheck(adam_epsilon > 0, "adam_epsilon", Str(adam_epsilon), "must be > 0");
  ConfigCheck(max_grad_norm > 0, "max_grad_norm", Str(max_grad_norm), "must be > 0");
  ConfigCheck(priority_eta >= 0 && priority_eta <= 1, "priority_eta", Str(priority_eta), "must be in [0, 1]");
  ConfigCheck(target_update_period >= 1, "target_update_period", std::to_string(target_update_period),
              "must be >= 1");
  ConfigCheck(policy_averaging >= 0 && policy_averaging <= 1, "policy_averaging", Str(policy_averaging),
              "must be in [0, 1] (0: the online weights)");
  ConfigCheck(threads >= 1 && threads <= 256, "threads", std::to_string(threads), "must be in [1, 256]");
}

int BurnInSteps(const ModelConfig& model, const LearningConfig& learning) {
  return model.lstm_size > 0 ? learning.burn_in : 0;
}

double LearningConfig::LearningRateAt(int64_t update) const {
  if (learning_rate_decay_updates == 0) return learning_rate;
  const double progress =
      std::min(1.0, static_cast<double>(update) / static_cast<double>(learning_rate_decay_updates));
  return learning_rate + progress * (learning_rate_final - learning_rate);
}

void ApplyAlgorithmPreset(LearningConfig* learning, ModelConfig* model) {
  const std::string& a = learning->algorithm;
  if (a == "custom") return;
  const int lstm = model->lstm_size > 0 ? model->lstm_size : 256;
  if (a == "dqn_cnn") {  // the paper's Fig. 8 baseline: depth frames, CNN, no LSTM
    learning->double_q = false;
    model->dueling = false;
    model->lstm_size = 0;
    model->use_rgb = false;
    model->use_vector = false;
    return;
  }
  // The CNN-LSTM algorithms of Table I, all with the full inputs.
  learning->double_q = a == "double" || a == "double_dueling";
  model->dueling = a == "dueling" || a == "double_dueling";
  model->lstm_size = lstm;
  model->use_rgb = true;
  model->use_vector = true;
}

}  // namespace trackgym::learner
