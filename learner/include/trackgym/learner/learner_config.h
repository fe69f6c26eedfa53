#pragma once
// LearningConfig: how the Q-network learns (the `learner` section of a run's
// YAML; the network's shape is policy::ModelConfig). No LibTorch here, so
// any component can read it.

#include <string>
#include <vector>

#include "trackgym/policy/model_config.h"

namespace trackgym::learner {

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
  // Rewards are multiplied by this before they enter the targets, so the
  // network learns values in these units (the optimal policy is the same).
  // Adam moves each weight by about the learning rate per update, so a value
  // of 9 (h(100), the interception in rescaled units) takes many times the
  // updates a value of 1 does (learner_test "ATerminalRewardLearnedIn...").
  // Reported returns and evaluations stay in the environment's units.
  double reward_scale = 1.0;
  double rescaling_epsilon = 1e-3;
  double huber_delta = 1.0;
  double learning_rate = 1e-4;
  // The learning rate falls linearly from learning_rate to
  // learning_rate_final over the first learning_rate_decay_updates updates,
  // then stays there; 0: constant. Late updates then move the greedy policy
  // less, so that checkpoints minutes apart agree (docs/results.md).
  double learning_rate_final = 0;
  int64_t learning_rate_decay_updates = 0;
  // The learning rate rises linearly from learning_rate / N to the schedule
  // above over the first N updates; 0: none. A fresh Adam moves every weight
  // by about the learning rate from its first update on, whatever the
  // gradient's size: a warm-up is the usual guard when fine-tuning. No preset
  // uses it: on a transferred policy, 1,000 warm-up updates kept less of it
  // (69%) than none (90%), and a constant 5e-5 the most (94%; docs/table1.md).
  int64_t learning_rate_warmup_updates = 0;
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
  // Network passes in "float32", "bfloat16" (CPU autocast: convolutions,
  // LSTM and linear layers in bfloat16; parameters, optimizer and loss in
  // float32), or "auto": bfloat16 where the CPU has it natively, else float32
  // (policy/precision.h).
  std::string precision = "float32";
  uint64_t seed = 1;                // network initialisation

  template <typename A> void Serialize(A* a) {
    a->Visit("algorithm", &algorithm);
    a->Visit("double_q", &double_q);
    a->Visit("gamma", &gamma);
    a->Visit("n_step", &n_step);
    a->Visit("burn_in", &burn_in);
    a->Visit("value_rescaling", &value_rescaling);
    a->Visit("reward_scale", &reward_scale);
    a->Visit("rescaling_epsilon", &rescaling_epsilon);
    a->Visit("huber_delta", &huber_delta);
    a->Visit("learning_rate", &learning_rate);
    a->Visit("learning_rate_final", &learning_rate_final);
    a->Visit("learning_rate_decay_updates", &learning_rate_decay_updates);
    a->Visit("learning_rate_warmup_updates", &learning_rate_warmup_updates);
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
int BurnInSteps(const policy::ModelConfig& model, const LearningConfig& learning);

// Applies `learning->algorithm` (unless "custom") to both sections.
void ApplyAlgorithmPreset(LearningConfig* learning, policy::ModelConfig* model);

// The network `learning.algorithm` builds from `model`: the model half of
// ApplyAlgorithmPreset, the one the actors act with and the learner trains.
policy::ModelConfig AlgorithmModel(policy::ModelConfig model, LearningConfig learning);

}  // namespace trackgym::learner
