#include "trackgym/learner/learner_config.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "trackgym/common/config_error.h"

namespace trackgym::learner {

namespace {
std::string Str(double v) { return std::to_string(v); }
}  // namespace

void LearningConfig::Validate() const {
  static const char* kAlgorithms[] = {"dqn", "double", "dueling", "double_dueling", "dqn_cnn", "custom"};
  bool known = false;
  for (const char* a : kAlgorithms) known = known || algorithm == a;
  ConfigCheck(known, "algorithm", algorithm,
              "must be one of dqn, double, dueling, double_dueling, dqn_cnn, custom");
  ConfigCheck(gamma > 0 && gamma <= 1, "gamma", Str(gamma), "must be in (0, 1]");
  ConfigCheck(n_step >= 1 && n_step <= 100, "n_step", std::to_string(n_step), "must be in [1, 100]");
  ConfigCheck(burn_in >= 0, "burn_in", std::to_string(burn_in), "must be >= 0");
  ConfigCheck(reward_scale > 0, "reward_scale", Str(reward_scale), "must be > 0");
  ConfigCheck(rescaling_epsilon >= 0, "rescaling_epsilon", Str(rescaling_epsilon), "must be >= 0");
  ConfigCheck(huber_delta > 0, "huber_delta", Str(huber_delta), "must be > 0");
  ConfigCheck(learning_rate > 0 && learning_rate < 1, "learning_rate", Str(learning_rate), "must be in (0, 1)");
  ConfigCheck(learning_rate_decay_updates >= 0, "learning_rate_decay_updates",
              std::to_string(learning_rate_decay_updates), "must be >= 0 (0: constant learning rate)");
  ConfigCheck(learning_rate_warmup_updates >= 0, "learning_rate_warmup_updates",
              std::to_string(learning_rate_warmup_updates), "must be >= 0 (0: no warm-up)");
  if (learning_rate_decay_updates > 0) {
    ConfigCheck(learning_rate_final > 0 && learning_rate_final <= learning_rate, "learning_rate_final",
                Str(learning_rate_final), "must be in (0, learning_rate] when learning_rate_decay_updates is set");
  }
  ConfigCheck(precision == "auto" || precision == "float32" || precision == "bfloat16", "precision", precision,
              "must be auto, float32 or bfloat16");
  ConfigCheck(adam_epsilon > 0, "adam_epsilon", Str(adam_epsilon), "must be > 0");
  ConfigCheck(max_grad_norm > 0, "max_grad_norm", Str(max_grad_norm), "must be > 0");
  ConfigCheck(priority_eta >= 0 && priority_eta <= 1, "priority_eta", Str(priority_eta), "must be in [0, 1]");
  ConfigCheck(target_update_period >= 1, "target_update_period", std::to_string(target_update_period),
              "must be >= 1");
  ConfigCheck(policy_averaging >= 0 && policy_averaging <= 1, "policy_averaging", Str(policy_averaging),
              "must be in [0, 1] (0: the online weights)");
  ConfigCheck(threads >= 1 && threads <= 256, "threads", std::to_string(threads), "must be in [1, 256]");
}

int BurnInSteps(const policy::ModelConfig& model, const LearningConfig& learning) {
  return model.lstm_size > 0 ? learning.burn_in : 0;
}

double LearningConfig::LearningRateAt(int64_t update) const {
  double rate = learning_rate;
  if (learning_rate_decay_updates > 0) {
    const double progress =
        std::min(1.0, static_cast<double>(update) / static_cast<double>(learning_rate_decay_updates));
    rate += progress * (learning_rate_final - learning_rate);
  }
  if (update < learning_rate_warmup_updates) {
    rate *= static_cast<double>(update + 1) / static_cast<double>(learning_rate_warmup_updates);
  }
  return rate;
}

void ApplyAlgorithmPreset(LearningConfig* learning, policy::ModelConfig* model) {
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

policy::ModelConfig AlgorithmModel(policy::ModelConfig model, LearningConfig learning) {
  ApplyAlgorithmPreset(&learning, &model);
  return model;
}

}  // namespace trackgym::learner
