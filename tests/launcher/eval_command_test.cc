// `trackgym eval`: which task a checkpoint is evaluated on (the run's own, or
// a preset's flown with the run's agent) and a real evaluation of a real
// checkpoint (LibTorch, ODE, OSMesa).
#include "trackgym/launcher/eval_command.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "child_process.h"
#include "learner_checkpoints.h"
#include "log_guard.h"
#include "tiny_config.h"
#include "trackgym/common/config_error.h"
#include "trackgym/common/config_loader.h"

namespace trackgym::launcher {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

void WriteFile(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

// A run of the tiny network trained on the basic scene with its own reward,
// and a checkpoint of it.
class EvalCommandTest : public testing::TrackGymTest {
 protected:
  void SetUp() override {
    TrackGymTest::SetUp();
    run_ = testing::TinyConfig();
    run_.env.reward.progress_reward = 2.5;
    run_.env.max_steps = 12;
    run_.training.evaluation.level = -1;
    fs::create_directories(dir_.path() + "/run");
    WriteFile(dir_.path() + "/run/config.yaml", ConfigToYaml(run_));
    ASSERT_TRUE(
        testing::SaveFreshCheckpoint(run_.model, run_.learner, dir_.path() + "/run/checkpoints/checkpoint-4").ok());
  }
  EvalOptions Options() const {
    EvalOptions o;
    o.checkpoint = dir_.path() + "/run";
    o.episodes = 2;
    return o;
  }
  TempDir dir_;
  run::RunConfig run_;
};

TEST_F(EvalCommandTest, WithoutEnvTheRunsOwnTaskIsEvaluated) {
  const EvalCommand eval(Options());
  EXPECT_EQ(eval.checkpoint(), dir_.path() + "/run/checkpoints/checkpoint-4");
  EXPECT_EQ(eval.config().env.scene.kind, "basic");
  EXPECT_EQ(eval.config().env.max_steps, 12);
}

TEST_F(EvalCommandTest, EnvTakesThePresetsTaskAndKeepsTheRunsAgent) {
  run::RunConfig preset = testing::TinyConfig();
  preset.env.scene.kind = "complex";
  preset.env.scene.num_obstacles = 7;
  preset.env.target.behavior = "random_waypoints";
  preset.env.curriculum.max_level = 3;
  preset.env.max_steps = 77;
  preset.training.evaluation.level = 2;
  preset.env.reward.progress_reward = 0;  // the preset's reward is not the run's
  preset.env.camera.horizontal_fov_deg = run_.env.camera.horizontal_fov_deg + 10;
  WriteFile(dir_.path() + "/complex.yaml", ConfigToYaml(preset));
  EvalOptions options = Options();
  options.env = dir_.path() + "/complex.yaml";
  const EvalCommand eval(options);
  EXPECT_EQ(eval.config().env.scene.kind, "complex");
  EXPECT_EQ(eval.config().env.scene.num_obstacles, 7);
  EXPECT_EQ(eval.config().env.target.behavior, "random_waypoints");
  EXPECT_EQ(eval.config().env.max_steps, 77);
  EXPECT_EQ(eval.config().env.curriculum.level, 2) << "the preset's evaluation level";
  EXPECT_DOUBLE_EQ(eval.config().env.reward.progress_reward, 2.5) << "the run's reward";
  EXPECT_DOUBLE_EQ(eval.config().env.camera.horizontal_fov_deg, run_.env.camera.horizontal_fov_deg) << "the run's camera";
}

TEST_F(EvalCommandTest, AnEnvThatNamesNoPresetIsRefusedNamingTheFlag) {
  EvalOptions options = Options();
  options.env = "no_such_scene";
  try {
    EvalCommand eval(options);
    ADD_FAILURE() << "accepted --env no_such_scene";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("--env"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("configs/no_such_scene.yaml"), std::string::npos) << e.what();
  }
}

TEST_F(EvalCommandTest, ACheckpointIsEvaluatedOverTheEpisodesAsked) {
  EvalCommand eval(Options());
  EXPECT_EQ(eval.run(), 0);
}

}  // namespace
}  // namespace trackgym::launcher
