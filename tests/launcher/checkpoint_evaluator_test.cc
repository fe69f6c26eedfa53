// CheckpointEvaluator and EvaluatePolicy: a run's checkpoints evaluated as
// they appear, the best kept. Real ODE, OSMesa and LibTorch; the policies are
// networks whose output layer is set by hand so that they always fly one way.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "log_guard.h"
#include "text_file.h"
#include "tiny_config.h"
#include "trackgym/common/checkpoint_directory.h"
#include "trackgym/launcher/checkpoint_evaluator.h"
#include "trackgym/launcher/policy_evaluation.h"
#include "trackgym/learner/r2d2_learner.h"
#include "trackgym/policy/acting_policy.h"
#include "trackgym/policy/network_weights.h"
#include "trackgym/sim/drone_env.h"

namespace trackgym::launcher {
namespace {

namespace fs = std::filesystem;

// The target hovers 4–5 m straight ahead at the agent's altitude: flying
// forward intercepts it, climbing never does.
run::RunConfig TinyConfig() {
  run::RunConfig c = testing::TinyConfig();
  c.env.target.behavior = "hover";
  c.env.curriculum.min_distance = 4;
  c.env.curriculum.max_distance = 5;
  c.env.curriculum.bearing_deg = 0;
  c.env.curriculum.altitude_offset = 0;
  c.training.evaluation.episodes = 4;
  c.training.evaluation.seed = 77;
  c.Validate();
  return c;
}

// A learner whose online network always prefers `action`.
learner::R2d2Learner AlwaysLearner(const run::RunConfig& config, sim::Action action) {
  learner::R2d2Learner l(config.model, config.learner);
  torch::NoGradGuard no_grad;
  for (auto& p : l.online()->named_parameters()) {
    if (p.key() == "advantage.weight") p.value().zero_();
    if (p.key() == "advantage.bias") {
      p.value().zero_();
      p.value()[static_cast<int>(action)] = 10;
    }
  }
  return l;
}

class CheckpointEvaluatorTest : public testing::TrackGymTest {
 protected:
  void SetUp() override {
    testing::TrackGymTest::SetUp();
    run_dir_ = fs::temp_directory_path() / ("trackgym-eval-test-" + std::to_string(::getpid()));
    fs::remove_all(run_dir_);
    fs::create_directories(run_dir_ / "checkpoints");
  }
  void TearDown() override {
    fs::remove_all(run_dir_);
    testing::TrackGymTest::TearDown();
  }
  std::string Checkpoint(int64_t update) const {
    return (run_dir_ / "checkpoints" / ("checkpoint-" + std::to_string(update))).string();
  }
  fs::path run_dir_;
};

TEST_F(CheckpointEvaluatorTest, EvaluationsAreRepeatableAndCountTableIColumnsAndEndings) {
  const run::RunConfig config = TinyConfig();
  learner::R2d2Learner forward = AlwaysLearner(config, sim::Action::kForward);
  EvaluationOptions options;
  options.episodes = 3;
  options.seed = 5;
  sim::EpisodeTally results[2];
  for (sim::EpisodeTally& r : results) {
    policy::ActingPolicy policy(config.model, 1);
    ASSERT_TRUE(policy.LoadWeights(policy::ExportWeights(forward.online())).ok());
    r = EvaluatePolicy(config.env, config.model, &policy, options, [] { return true; });
  }
  EXPECT_EQ(results[0].episodes, 3);
  EXPECT_EQ(results[0].successes(), 3) << "flying forward intercepts a target straight ahead";
  EXPECT_GT(results[0].mean_interception_steps(), 1);
  EXPECT_LT(results[0].mean_interception_steps(), config.env.max_steps);
  EXPECT_EQ(results[0].steps_in_successes, results[1].steps_in_successes);
  EXPECT_DOUBLE_EQ(results[0].total_return, results[1].total_return);

  learner::R2d2Learner up = AlwaysLearner(config, sim::Action::kUp);
  policy::ActingPolicy climbing(config.model, 1);
  ASSERT_TRUE(climbing.LoadWeights(policy::ExportWeights(up.online())).ok());
  const sim::EpisodeTally climbed = EvaluatePolicy(config.env, config.model, &climbing, options, [] { return true; });
  EXPECT_EQ(climbed.successes(), 0);
  EXPECT_EQ(climbed.ended(Termination::kTimeLimit), 3) << "30 steps of climbing stay below the 100 m ceiling";

  policy::ActingPolicy policy(config.model, 1);
  int steps = 0;
  const sim::EpisodeTally stopped =
      EvaluatePolicy(config.env, config.model, &policy, options, [&] { return ++steps <= 2; });
  EXPECT_EQ(stopped.episodes, 0) << "an episode cut short is not counted";
}

TEST_F(CheckpointEvaluatorTest, RecordsAVideoAndAPngPerStepOfEachEpisode) {
  const run::RunConfig config = TinyConfig();
  learner::R2d2Learner forward = AlwaysLearner(config, sim::Action::kForward);
  policy::ActingPolicy policy(config.model, 1);
  ASSERT_TRUE(policy.LoadWeights(policy::ExportWeights(forward.online())).ok());
  EvaluationOptions options;
  options.episodes = 2;
  options.record_dir = (run_dir_ / "recorded").string();
  options.record_frames = true;
  const sim::EpisodeTally r = EvaluatePolicy(config.env, config.model, &policy, options, [] { return true; });
  ASSERT_EQ(r.successes(), 2);
  int64_t pngs = 0;
  for (int e = 0; e < 2; ++e) {
    const fs::path dir = run_dir_ / "recorded" / ("episode_" + std::to_string(e));
    ASSERT_TRUE(fs::exists(dir / "episode.avi")) << dir;
    EXPECT_GT(fs::file_size(dir / "episode.avi"), 1000u);
    EXPECT_TRUE(fs::exists(dir / "frame_000.png")) << "the first observation, before any step";
    for (const auto& f : fs::directory_iterator(dir)) pngs += f.path().extension() == ".png";
  }
  EXPECT_EQ(pngs, r.steps_in_successes + 2) << "one frame per step plus each episode's first observation";
}

TEST_F(CheckpointEvaluatorTest, KeepsTheBestCheckpointAndSkipsOnesAlreadyEvaluated) {
  const run::RunConfig config = TinyConfig();
  ASSERT_TRUE(AlwaysLearner(config, sim::Action::kUp).SaveCheckpoint(Checkpoint(10)).ok());
  CheckpointEvaluator evaluator(config, run_dir_.string());
  const auto always = [] { return true; };

  CheckpointEvaluation e;
  ASSERT_TRUE(evaluator.EvaluateNewest(1.5, always, &e).ok());
  EXPECT_EQ(e.update, 10);
  EXPECT_EQ(e.result.episodes, 4);
  EXPECT_EQ(e.result.successes(), 0) << "climbing never reaches the target";
  EXPECT_TRUE(e.best) << "the first evaluation is the best so far";
  EXPECT_EQ(evaluator.best_checkpoint(), (run_dir_ / "best" / "checkpoint-10").string());
  EXPECT_EQ(evaluator.EvaluateNewest(2, always, &e).code(), StatusCode::kNotFound);

  ASSERT_TRUE(AlwaysLearner(config, sim::Action::kForward).SaveCheckpoint(Checkpoint(20)).ok());
  // The learner prunes the checkpoint while it is being evaluated.
  const auto pruned_meanwhile = [&] {
    std::filesystem::remove_all(Checkpoint(20));
    return true;
  };
  ASSERT_TRUE(evaluator.EvaluateNewest(3, pruned_meanwhile, &e).ok());
  ASSERT_FALSE(std::filesystem::exists(Checkpoint(20)));
  EXPECT_EQ(e.update, 20);
  EXPECT_EQ(e.result.successes(), 4);
  EXPECT_TRUE(e.best);
  const auto best = CompleteCheckpoints((run_dir_ / "best").string(), "MANIFEST");
  ASSERT_EQ(best.size(), 1u) << "the previous best is removed";
  EXPECT_EQ(best[0].first, 20u);
  learner::R2d2Learner loaded(config.model, config.learner);
  ASSERT_TRUE(loaded.LoadCheckpoint(best[0].second).ok()) << "the best copy is a complete checkpoint";
  for (const auto& entry : std::filesystem::directory_iterator(run_dir_)) {
    EXPECT_EQ(entry.path().filename().string().rfind(".evaluating-", 0), std::string::npos)
        << entry.path() << " left behind";
  }

  ASSERT_TRUE(AlwaysLearner(config, sim::Action::kUp).SaveCheckpoint(Checkpoint(30)).ok());
  ASSERT_TRUE(evaluator.EvaluateNewest(4, always, &e).ok());
  EXPECT_FALSE(e.best) << "a worse checkpoint does not replace the best";
  EXPECT_EQ(evaluator.best()->update, 20);

  // Stopped mid-way: nothing is recorded and the checkpoint stays new.
  ASSERT_TRUE(AlwaysLearner(config, sim::Action::kForward).SaveCheckpoint(Checkpoint(40)).ok());
  EXPECT_EQ(evaluator.EvaluateNewest(5, [] { return false; }, &e).code(), StatusCode::kUnavailable);

  const std::string csv = testing::ReadTextFile(evaluator.csv_path());
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4) << csv;  // header + checkpoints 10, 20, 30
  EXPECT_EQ(csv.rfind("time_s,update,", 0), 0u) << csv;

  // A resumed run picks up where the last one left off.
  CheckpointEvaluator resumed(config, run_dir_.string());
  ASSERT_TRUE(resumed.best().has_value());
  EXPECT_EQ(resumed.best()->update, 20);
  EXPECT_EQ(resumed.best()->result.successes(), 4);
  ASSERT_TRUE(resumed.EvaluateNewest(6, always, &e).ok());
  EXPECT_EQ(e.update, 40);
  EXPECT_FALSE(e.best) << "equal success and reward: the earlier best stays";
}

TEST_F(CheckpointEvaluatorTest, AResumedRunReadsBackHowEpisodesEndedAndReadsEightColumnFiles) {
  const run::RunConfig config = TinyConfig();
  ASSERT_TRUE(AlwaysLearner(config, sim::Action::kUp).SaveCheckpoint(Checkpoint(10)).ok());
  CheckpointEvaluation e;
  {
    CheckpointEvaluator evaluator(config, run_dir_.string());
    ASSERT_TRUE(evaluator.EvaluateNewest(1, [] { return true; }, &e).ok());
    ASSERT_EQ(e.result.ended(Termination::kTimeLimit), 4) << "climbing ends every episode by the time limit";
  }
  CheckpointEvaluator resumed(config, run_dir_.string());
  ASSERT_TRUE(resumed.best().has_value());
  EXPECT_EQ(resumed.best()->result.ended(Termination::kTimeLimit), 4);
  EXPECT_EQ(resumed.best()->result.successes(), 0);

  // A run from before the ending columns: its rows still count.
  fs::remove(resumed.csv_path());
  std::ofstream(resumed.csv_path())
      << "time_s,update,episodes,successes,success_rate,mean_interception_steps,mean_return,best\n"
         "12.0,10,4,3,0.7500,20.00,5.500000,1\n";
  CheckpointEvaluator older(config, run_dir_.string());
  ASSERT_TRUE(older.best().has_value());
  EXPECT_EQ(older.best()->update, 10);
  EXPECT_EQ(older.best()->result.successes(), 3);
  EXPECT_EQ(older.best()->result.steps_in_successes, 60);
  EXPECT_DOUBLE_EQ(older.best()->result.mean_return(), 5.5);
}

}  // namespace
}  // namespace trackgym::launcher
