// EpisodeRunner: the actor's loop without transport — one action per step,
// sequences that cover the whole episode with the weights version they were
// acted with, early stops by its hooks. Real ODE, OSMesa and LibTorch.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "log_guard.h"
#include "tiny_config.h"
#include "trackgym/actor/episode_runner.h"
#include "trackgym/actor/run_seeds.h"
#include "trackgym/common/message_validation.h"
#include "trackgym/policy/libtorch_settings.h"
#include "trackgym/run/run_config.h"

namespace trackgym::actor {
namespace {

run::RunConfig TinyConfig() {
  run::RunConfig c = testing::TinyConfig();
  c.Validate();
  return c;
}

using EpisodeRunnerTest = testing::TrackGymTest;

TEST_F(EpisodeRunnerTest, EveryStepIsActedOnceAndItsSequencesCoverTheEpisode) {
  const run::RunConfig config = TinyConfig();
  EpisodeRunner runner(run::EpisodeSections(config), 3, 11);
  int acts = 0;
  std::vector<msg::Sequence> sequences;
  EpisodeHooks hooks;
  hooks.before_act = [&] { return static_cast<uint64_t>(100 + acts++); };
  hooks.publish = [&](std::vector<msg::Sequence>&& completed) {
    for (auto& s : completed) sequences.push_back(std::move(s));
    return true;
  };
  const auto last = runner.Run(42, 5, 1.0, hooks);
  ASSERT_TRUE(last.has_value());
  const int steps = last->info.step;
  EXPECT_TRUE(last->terminated || last->truncated);
  EXPECT_EQ(acts, steps);
  EXPECT_EQ(runner.env_steps(), steps);
  EXPECT_GT(runner.env_seconds(), 0);
  EXPECT_GT(runner.act_seconds(), 0);

  ASSERT_FALSE(sequences.empty());
  std::map<uint32_t, int> covered;  // episode step -> sequences holding it
  for (const auto& s : sequences) {
    EXPECT_TRUE(ValidateSequence(s).ok());
    EXPECT_EQ(s.actor_id(), 3u);
    EXPECT_EQ(s.episode_id(), 42u);
    EXPECT_EQ(s.lstm_h().size(), 16u);
    EXPECT_GE(s.weights_version(), 100u);
    EXPECT_LT(s.weights_version(), 100u + static_cast<uint64_t>(steps));
    for (uint32_t t = 0; t < s.num_steps(); ++t) ++covered[s.first_step() + t];
  }
  for (int t = 0; t < steps; ++t) EXPECT_GT(covered[static_cast<uint32_t>(t)], 0) << "step " << t;
  const msg::Sequence& final_one = sequences.back();
  EXPECT_EQ(final_one.first_step() + final_one.num_steps(), static_cast<uint32_t>(steps));
  EXPECT_NE(final_one.step_end().back(), 0) << "the episode's end is in its last sequence";
}

// The replay server refuses sequences that do not fit ModelContractOf(its
// config); every algorithm's actors must make ones that do (dqn_cnn sends
// depth frames only and no LSTM state).
TEST_F(EpisodeRunnerTest, EveryAlgorithmsSequencesFitItsRunsModelContract) {
  for (const char* algorithm : {"double_dueling", "dueling", "double", "dqn", "dqn_cnn"}) {
    run::RunConfig config = TinyConfig();
    config.learner.algorithm = algorithm;
    config.Validate();
    EpisodeRunner runner(run::EpisodeSections(config), 0, 1);
    std::vector<msg::Sequence> sequences;
    EpisodeHooks hooks;
    hooks.before_act = [] { return uint64_t{1}; };
    hooks.publish = [&](std::vector<msg::Sequence>&& completed) {
      for (auto& s : completed) sequences.push_back(std::move(s));
      return true;
    };
    ASSERT_TRUE(runner.Run(1, 2, 1.0, hooks).has_value()) << algorithm;
    ASSERT_FALSE(sequences.empty()) << algorithm;
    for (const auto& s : sequences) {
      EXPECT_TRUE(CheckSequenceFitsModel(s, ModelContractOf(config)).ok()) << algorithm;
    }
  }
}

TEST_F(EpisodeRunnerTest, HooksEndAnEpisodeEarly) {
  EpisodeRunner runner(run::EpisodeSections(TinyConfig()), 0, 1);
  int steps = 0;
  EpisodeHooks stop_after_three;
  stop_after_three.keep_going = [&] { return ++steps < 3; };
  EXPECT_FALSE(runner.Run(1, 7, 0.0, stop_after_three).has_value());
  EXPECT_EQ(runner.env_steps(), 3);

  EpisodeHooks refuse_to_publish;
  refuse_to_publish.publish = [](std::vector<msg::Sequence>&&) { return false; };
  EXPECT_FALSE(runner.Run(2, 7, 0.0, refuse_to_publish).has_value());
  EXPECT_EQ(runner.env_steps(), 3) << "stopped before its first step";

  EXPECT_TRUE(runner.Run(3, 7, 1.0, EpisodeHooks{}).has_value()) << "the runner is reusable after an early stop";
}

// Fraction of steps that repeat the previous step's action, over `episodes`
// episodes acted at ε = 1.
double RepeatedActionFraction(const run::RunConfig& config, int episodes) {
  EpisodeRunner runner(run::EpisodeSections(config), 0, 5);
  int repeats = 0, pairs = 0;
  for (int e = 0; e < episodes; ++e) {
    std::map<uint32_t, int> actions;  // episode step -> action
    EpisodeHooks hooks;
    hooks.publish = [&](std::vector<msg::Sequence>&& completed) {
      for (const auto& s : completed) {
        for (uint32_t t = 0; t < s.num_steps(); ++t) actions[s.first_step() + t] = s.actions()[t];
      }
      return true;
    };
    EXPECT_TRUE(runner.Run(static_cast<uint64_t>(e), 100 + static_cast<uint64_t>(e), 1.0, hooks).has_value());
    for (auto it = std::next(actions.begin()); it != actions.end(); ++it) {
      ++pairs;
      repeats += it->second == std::prev(it)->second;
    }
  }
  return static_cast<double>(repeats) / pairs;
}

TEST_F(EpisodeRunnerTest, ExtendedExplorationHoldsRandomActions) {
  run::RunConfig config = TinyConfig();
  EXPECT_NEAR(RepeatedActionFraction(config, 8), 1.0 / 6, 0.1) << "ε-greedy: independent draws";
  config.actor.exploration_max_duration = 10;
  config.actor.exploration_duration_exponent = 0.5;  // mean run 4.5 steps
  EXPECT_GT(RepeatedActionFraction(config, 8), 0.6) << "εz-greedy: runs of one action";
}

// What actor `actor_id` of a run seeded `run_seed` does in its first
// `episodes` episodes, as the actor process seeds them: every action and reward.
std::vector<float> FirstEpisodes(const run::RunConfig& config, uint64_t run_seed, int actor_id, int episodes) {
  policy::SeedWeightInitialisation(run_seed);  // as the learner initialises the weights the actor receives
  EpisodeRunner runner(run::EpisodeSections(config), actor_id, ExplorationSeed(run_seed, actor_id));
  std::vector<float> trace;
  for (int e = 0; e < episodes; ++e) {
    EpisodeHooks hooks;
    hooks.publish = [&](std::vector<msg::Sequence>&& completed) {
      for (const auto& s : completed) {
        for (uint32_t t = 0; t < s.num_steps(); ++t) {
          trace.push_back(static_cast<float>(s.actions()[t]));
          trace.push_back(s.rewards()[t]);
        }
      }
      return true;
    };
    const auto last = runner.Run(static_cast<uint64_t>(e), EpisodeSeed(run_seed, actor_id, e), 0.3, hooks);
    EXPECT_TRUE(last.has_value());
  }
  return trace;
}

TEST_F(EpisodeRunnerTest, TheSameRunSeedPlaysTheSameFirstEpisodes) {
  const run::RunConfig config = TinyConfig();
  const std::vector<float> first = FirstEpisodes(config, 7, 1, 2);
  EXPECT_FALSE(first.empty());
  EXPECT_EQ(FirstEpisodes(config, 7, 1, 2), first);
  EXPECT_NE(FirstEpisodes(config, 8, 1, 2), first) << "another run seed";
  EXPECT_NE(FirstEpisodes(config, 7, 0, 2), first) << "another actor of the same run";
}

TEST(RunSeedsTest, EpisodeSeedsDifferAcrossEpisodesActorsAndRuns) {
  std::set<uint64_t> seeds;
  for (uint64_t run = 1; run <= 3; ++run) {
    for (int actor = 0; actor < 4; ++actor) {
      for (uint64_t e = 0; e < 100; ++e) seeds.insert(EpisodeSeed(run, actor, e));
    }
  }
  EXPECT_EQ(seeds.size(), 3u * 4u * 100u);
  EXPECT_EQ(EpisodeSeed(5, 2, 9), EpisodeSeed(5, 2, 9));
}

}  // namespace
}  // namespace trackgym::actor
