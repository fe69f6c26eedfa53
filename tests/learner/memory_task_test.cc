// Learning test on a small partially observable task: the cue that decides
// which action pays at the end of a 12-step episode is visible only in the
// frame of step 4. With 4-frame stacks, the deciding step 11 sees no cue at
// all, so only memory can solve it: the LSTM model must learn the optimal
// policy, the model without LSTM cannot beat chance. Episodes are cut into
// overlapping 8-step sequences (steps 0–7 and 4–11) as actors cut them; the
// second starts from the LSTM state the actor stored at step 4 and burns in
// one step before learning: the recurrent path, the stored state and the
// burn-in work together or the task is not solved.
#include <gtest/gtest.h>

#include <deque>
#include <random>

#include "trackgym/policy/acting_policy.h"
#include "trackgym/learner/r2d2_learner.h"

namespace trackgym::learner {
namespace {

constexpr int kEpisodeSteps = 12;
constexpr int kCueStep = 4;
constexpr int kSide = 8;
constexpr int kStack = 4;
constexpr int kSequenceSteps = 8;
constexpr int kSequenceStarts[] = {0, 4};

struct Sequence {
  torch::Tensor depth;  // [T + K, H, W]
  torch::Tensor actions, rewards, discounts, ends;  // [T]
  torch::Tensor h, c;   // [L] at the first observation (empty without LSTM)
};

policy::ModelConfig MemoryModel(int lstm_size) {
  policy::ModelConfig m;
  m.height = m.width = kSide;
  m.frame_stack = kStack;
  m.use_rgb = false;
  m.use_vector = false;
  m.conv_channels = {8};
  m.conv_kernels = {3};
  m.conv_strides = {1};
  m.fc_size = 32;
  m.lstm_size = lstm_size;
  m.num_actions = 2;
  return m;
}

LearningConfig MemoryLearning() {
  LearningConfig l;
  l.algorithm = "custom";  // keep the LSTM choice of each model
  l.double_q = true;
  l.gamma = 0.9;
  l.n_step = 2;
  l.burn_in = 1;
  l.learning_rate = 2e-3;
  l.target_update_period = 25;
  l.threads = 1;
  return l;
}

class MemoryTaskRunner {
 public:
  MemoryTaskRunner(int lstm_size, uint64_t seed)
      : model_(MemoryModel(lstm_size)), learner_(model_, MemoryLearning()), actor_(model_, seed), rng_(seed) {
    SyncActor();
  }

  // One episode with the actor; returns whether the final action matched the cue.
  bool Episode(double epsilon, bool store) {
    const int cue = static_cast<int>(rng_() % 2);
    // Frames o_0 .. o_12 with three copies of o_0 as history before them; only
    // o_4 shows the cue.
    std::vector<torch::Tensor> frames;
    for (int t = -(kStack - 1); t <= kEpisodeSteps; ++t) {
      frames.push_back(t == kCueStep ? torch::full({kSide, kSide}, cue ? 1.0f : 0.5f)
                                     : torch::zeros({kSide, kSide}));
    }
    policy::RecurrentState state = actor_.InitialState();
    std::vector<policy::RecurrentState> states;
    std::vector<int64_t> actions;
    std::vector<float> rewards;
    for (int t = 0; t < kEpisodeSteps; ++t) {
      states.push_back(state);
      policy::NetworkInput obs;
      obs.depth = torch::stack(std::vector<torch::Tensor>(frames.begin() + t, frames.begin() + t + kStack)).unsqueeze(0);
      const policy::ActResult r = actor_.Act(obs, state, epsilon);
      state = r.state;
      actions.push_back(r.action);
      rewards.push_back(t == kEpisodeSteps - 1 ? (r.action == cue ? 1.0f : -1.0f) : 0.0f);
    }
    if (store) {
      for (int start : kSequenceStarts) {
        Sequence s;
        s.depth = torch::stack(std::vector<torch::Tensor>(frames.begin() + start,
                                                          frames.begin() + start + kSequenceSteps + kStack));
        s.actions = torch::tensor(std::vector<int64_t>(actions.begin() + start, actions.begin() + start + kSequenceSteps));
        s.rewards = torch::tensor(std::vector<float>(rewards.begin() + start, rewards.begin() + start + kSequenceSteps));
        s.discounts = torch::ones({kSequenceSteps});
        s.ends = torch::zeros({kSequenceSteps});
        if (start + kSequenceSteps == kEpisodeSteps) {
          s.discounts[kSequenceSteps - 1] = 0;
          s.ends[kSequenceSteps - 1] = 1;
        }
        if (model_.lstm_size > 0) {
          s.h = states[start].h.squeeze(0).detach().clone();
          s.c = states[start].c.squeeze(0).detach().clone();
        }
        buffer_.push_back(std::move(s));
        if (buffer_.size() > 2000) buffer_.pop_front();
      }
    }
    return rewards.back() > 0;
  }

  void Train(int updates) {
    for (int i = 0; i < updates; ++i) {
      learner_.Update(Sample(32));
      if (learner_.updates() % 10 == 0) SyncActor();
    }
  }

  double Evaluate(int episodes) {
    int wins = 0;
    for (int e = 0; e < episodes; ++e) wins += Episode(0.0, false);
    return static_cast<double>(wins) / episodes;
  }

  size_t stored() const { return buffer_.size(); }

 private:
  void SyncActor() { ASSERT_TRUE(actor_.LoadWeights(policy::ExportWeights(learner_.online())).ok()); }

  TrainingBatch Sample(int size) {
    std::vector<torch::Tensor> depth, actions, rewards, discounts, ends, h, c;
    for (int i = 0; i < size; ++i) {
      const Sequence& s = buffer_[rng_() % buffer_.size()];
      depth.push_back(s.depth);
      actions.push_back(s.actions);
      rewards.push_back(s.rewards);
      discounts.push_back(s.discounts);
      ends.push_back(s.ends);
      h.push_back(s.h);
      c.push_back(s.c);
    }
    TrainingBatch b;
    b.observations.depth = torch::stack(depth);
    b.actions = torch::stack(actions);
    b.rewards = torch::stack(rewards);
    b.discounts = torch::stack(discounts);
    b.ends = torch::stack(ends);
    b.mask = torch::ones_like(b.rewards);
    if (model_.lstm_size > 0) b.initial_state = {torch::stack(h), torch::stack(c)};
    b.is_weights = torch::ones({size});
    return b;
  }

  policy::ModelConfig model_;
  R2d2Learner learner_;
  policy::ActingPolicy actor_;
  std::mt19937_64 rng_;
  std::deque<Sequence> buffer_;
};

double LearnMemoryTask(int lstm_size, uint64_t seed) {
  torch::manual_seed(seed);
  MemoryTaskRunner runner(lstm_size, seed);
  for (int round = 0; round < 150; ++round) {
    const double epsilon = std::max(0.1, 0.5 - round * 0.004);
    for (int e = 0; e < 4; ++e) runner.Episode(epsilon, true);
    if (runner.stored() >= 64) runner.Train(4);
  }
  return runner.Evaluate(200);
}

TEST(MemoryTaskTest, LstmLearnsTheOptimalPolicyWithoutLstmStaysAtChance) {
  const double with_lstm = LearnMemoryTask(32, 1);
  const double without_lstm = LearnMemoryTask(0, 1);
  std::printf("memory task success: with LSTM %.2f, without %.2f\n", with_lstm, without_lstm);
  EXPECT_GE(with_lstm, 0.95);
  EXPECT_LE(without_lstm, 0.7);
}

}  // namespace
}  // namespace trackgym::learner
