// `trackgym experiment` end to end on a tiny grid (2 methods × 2 stages × 1
// seed, a 36×48 camera, a narrow network, a few dozen episodes per stage):
// every run is a real `trackgym train` over Fast DDS. The table has every row
// and mark, both figures exist, the second stage starts from the first
// stage's weights (compared byte for byte), and a runner killed with SIGKILL
// in the middle resumes without redoing the finished run. Also `trackgym
// train --init-from` with a network that does not fit.
#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>

#include "child_process.h"
#include "learner_checkpoints.h"
#include "log_guard.h"
#include "shm_check.h"
#include "test_domains.h"
#include "text_file.h"
#include "trackgym/common/config_loader.h"
#include "trackgym/common/poll_until.h"
#include "trackgym/run/run_config.h"
#include "trackgym/sim/drone_env.h"
#include "trackgym/launcher/experiment_eta.h"
#include "trackgym/launcher/experiment_report.h"
#include "trackgym/launcher/experiment_spec.h"
#include "trackgym/launcher/shm_janitor.h"

namespace trackgym::testing {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

std::unique_ptr<ChildProcess> Launch(const std::string& args, const std::string& log) {
  return std::make_unique<ChildProcess>(std::vector<std::string>{
      "/bin/sh", "-c", std::string("exec ") + TRACKGYM_PATH + " " + args + " > " + log + " 2>&1"});
}

void WriteFile(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

// The online weights of the learner checkpoint at `path`.
std::vector<uint8_t> OnlineWeights(const std::string& run_dir, const std::string& checkpoint) {
  const auto config = LoadConfig<run::RunConfig>(run_dir + "/config.yaml");
  std::vector<uint8_t> bytes;
  const Status s = testing::CheckpointOnlineWeights(config.model, config.learner, checkpoint, &bytes);
  EXPECT_TRUE(s.ok()) << s.ToString();
  return bytes;
}

class ExperimentTest : public TrackGymTest {
 protected:
  void SetUp() override {
    TrackGymTest::SetUp();
    const std::string tiny = std::string(TRACKGYM_SOURCE_DIR) + "/tests/data/tiny_cluster.yaml";
    // Episodes of at most 15 steps, so that a stage of 24 episodes takes seconds.
    WriteFile(dir_.path() + "/basic.yaml", "base: " + tiny + "\nenv:\n  max_steps: 15\ntransport:\n  domain_id: " +
                                               std::to_string(domains::kExperiment) + "\n");
    WriteFile(dir_.path() + "/complex.yaml",
              "base: basic.yaml\nenv:\n  scene:\n    kind: complex\n    num_obstacles: 6\n    region_half_size: 15\n"
              "  target:\n    behavior: random_waypoints\n    speed: 0.5\n");
    spec_ = dir_.path() + "/spec.yaml";
    WriteFile(spec_,
              "seeds: [3]\nactors: 1\nsmoothing: 5\nkeep_replay: false\n"
              "stages:\n"
              "  - {name: basic, config: basic.yaml, max_episodes: 24, marks: [12], duration: 4m}\n"
              "  - {name: complex, config: complex.yaml, init_from: basic, max_episodes: 24, marks: [12], "
              "duration: 4m}\n"
              "evaluation: {episodes: 2, seed: 1000000}\n"
              "methods:\n"
              "  - {name: DD, set: [learner.algorithm=double_dueling]}\n"
              "  - {name: CNN, set: [learner.algorithm=dqn_cnn, env.reward.kind=no_cascade]}\n");
  }

  std::string Run(const std::string& method, const std::string& stage) const {
    return out_ + "/runs/" + method + "/seed-3/" + stage;
  }

  TempDir dir_;
  std::string spec_;
  std::string out_ = dir_.path() + "/experiment";
};

TEST_F(ExperimentTest, TinyGridRunsTabulatesTransfersAndResumesAfterSigkill) {
  const auto shm_before = launcher::FastDdsShmFiles();
  auto first = Launch("experiment " + spec_ + " --dir " + out_, dir_.path() + "/first.out");
  // Kill the runner once the first run is done and the second has started.
  ASSERT_TRUE(PollUntil([&] { return fs::exists(Run("DD", "complex") + "/config.yaml"); }, 240s))
      << ReadTextFile(dir_.path() + "/first.out");
  ASSERT_TRUE(fs::exists(Run("DD", "basic") + "/DONE"));
  // keep_replay: false. The done run's replay data is gone before the next run starts.
  EXPECT_FALSE(fs::exists(Run("DD", "basic") + "/replay_checkpoints"));
  EXPECT_FALSE(fs::exists(Run("DD", "basic") + "/experience_log"));
  const auto done_time = fs::last_write_time(Run("DD", "basic") + "/DONE");
  const std::string basic_episodes = ReadTextFile(Run("DD", "basic") + "/episodes.csv");
  first->Signal(SIGKILL);
  ASSERT_TRUE(first->Wait(10s).has_value());

  auto resumed = Launch("experiment --resume " + out_, dir_.path() + "/resumed.out");
  const auto code = resumed->Wait(480s);
  const std::string out = ReadTextFile(dir_.path() + "/resumed.out");
  ASSERT_TRUE(code.has_value()) << out;
  ASSERT_EQ(*code, 0) << out;
  // The killed runner's training processes stopped in order: nothing left in /dev/shm.
  EXPECT_EQ(LeftBehindShmFiles(shm_before, domains::kExperiment), std::vector<std::string>{});

  // The finished run was not redone.
  EXPECT_EQ(fs::last_write_time(Run("DD", "basic") + "/DONE"), done_time);
  EXPECT_EQ(ReadTextFile(Run("DD", "basic") + "/episodes.csv"), basic_episodes);
  EXPECT_EQ(out.find("run 1 of 4"), std::string::npos) << out;
  EXPECT_NE(out.find("run 2 of 4"), std::string::npos) << out;
  for (const char* method : {"DD", "CNN"}) {
    for (const char* stage : {"basic", "complex"}) {
      EXPECT_TRUE(fs::exists(Run(method, stage) + "/DONE")) << method << stage;
      EXPECT_FALSE(fs::exists(Run(method, stage) + "/replay_checkpoints")) << method << stage;
      EXPECT_FALSE(fs::exists(Run(method, stage) + "/experience_log")) << method << stage;
      EXPECT_TRUE(fs::exists(Run(method, stage) + "/checkpoints")) << method << stage;
    }
  }

  // Every row and mark, in both stages.
  const std::string table = ReadTextFile(out_ + "/table.md");
  for (const char* stage : {"## Stage basic", "## Stage complex"}) EXPECT_NE(table.find(stage), std::string::npos) << table;
  for (const char* row : {"| 12 | DD | ", "| 24 | DD | ", "| 12 | CNN | ", "| 24 | CNN | "}) {
    size_t count = 0;
    for (size_t at = table.find(row); at != std::string::npos; at = table.find(row, at + 1)) ++count;
    EXPECT_EQ(count, 2u) << row << "\n" << table;
  }
  // Every run's training time and the total.
  for (const char* row : {"| DD | 3 | basic | 24 | ", "| DD | 3 | complex | 24 | ", "| CNN | 3 | basic | 24 | ",
                          "| CNN | 3 | complex | 24 | "}) {
    EXPECT_NE(table.find(row), std::string::npos) << row << "\n" << table;
  }
  EXPECT_NE(table.find("\nTotal: "), std::string::npos) << table;
  EXPECT_EQ(table.find("without a recorded time"), std::string::npos) << table;
  EXPECT_EQ(table.find("trained at once"), std::string::npos) << "one run at a time\n" << table;
  for (const char* method : {"DD", "CNN"}) {
    for (const char* stage : {"basic", "complex"}) {
      EXPECT_GT(launcher::RunTrainSeconds(Run(method, stage)), 0) << method << stage;
    }
  }
  const std::string csv = ReadTextFile(out_ + "/table.csv");
  EXPECT_NE(csv.find("complex,24,CNN,1,"), std::string::npos) << csv;
  EXPECT_TRUE(fs::exists(out_ + "/figure6.png"));
  EXPECT_TRUE(fs::exists(out_ + "/figure7.png"));

  // Each complex run started from its method's final basic weights, with fresh counters.
  for (const char* method : {"DD", "CNN"}) {
    const std::string basic_final = Run(method, "basic") + "/marks/episodes-24";
    const std::string transferred = Run(method, "complex") + "/checkpoints/checkpoint-0";
    ASSERT_TRUE(fs::exists(transferred + "/MANIFEST")) << method;
    EXPECT_EQ(OnlineWeights(Run(method, "complex"), transferred), OnlineWeights(Run(method, "basic"), basic_final))
        << method;
    const auto config = LoadConfig<run::RunConfig>(Run(method, "complex") + "/config.yaml");
    EXPECT_EQ(config.training.init_from, fs::absolute(basic_final).lexically_normal().string());
  }
}

// `parallel: 2` trains both chains at once, each writing to its own log; SIGTERM stops both with their final
// checkpoints, and a resume finishes both.
TEST_F(ExperimentTest, ParallelChainsTrainSideBySideStopTogetherAndResume) {
  WriteFile(spec_, "seeds: [3]\nactors: 1\nparallel: 2\nkeep_replay: false\n"
                   "stages:\n  - {name: basic, config: basic.yaml, max_episodes: 120, duration: 4m}\n"
                   "evaluation: {episodes: 2, seed: 1000000}\n"
                   "methods:\n  - {name: DD, set: [learner.algorithm=double_dueling]}\n"
                   "  - {name: CNN, set: [learner.algorithm=dqn_cnn, env.reward.kind=no_cascade]}\n");
  const auto shm_before = launcher::FastDdsShmFiles();
  auto first = Launch("experiment " + spec_ + " --dir " + out_, dir_.path() + "/first.out");
  const auto training = [&](const char* method) {
    return fs::exists(Run(method, "basic") + "/config.yaml") && !fs::exists(Run(method, "basic") + "/DONE");
  };
  // Both train at once, and both have learned (a checkpoint to resume from) before they are stopped.
  ASSERT_TRUE(PollUntil([&] { return training("DD") && training("CNN"); }, 120s))
      << ReadTextFile(dir_.path() + "/first.out");
  const auto learned = [&](const char* method) {
    static const std::regex kUpdated("\"updates\":[1-9]");
    return std::regex_search(ReadTextFile(Run(method, "basic") + "/metrics.jsonl"), kUpdated);
  };
  ASSERT_TRUE(PollUntil([&] { return learned("DD") && learned("CNN"); }, 120s))
      << ReadTextFile(dir_.path() + "/first.out");
  ASSERT_TRUE(training("DD") && training("CNN")) << "the stages are long enough to be stopped in the middle";
  first->Signal(SIGTERM);
  const auto stopped = first->Wait(90s);
  ASSERT_TRUE(stopped.has_value()) << ReadTextFile(dir_.path() + "/first.out");
  EXPECT_EQ(*stopped, 130) << ReadTextFile(dir_.path() + "/first.out");
  for (const char* method : {"DD", "CNN"}) {
    EXPECT_FALSE(fs::exists(Run(method, "basic") + "/DONE")) << method;
    EXPECT_FALSE(fs::is_empty(Run(method, "basic") + "/checkpoints")) << method << ": no final checkpoint";
    // Side by side, each training's output is in its own log, not the runner's.
    const std::string log = ReadTextFile(out_ + "/runs/" + method + "/seed-3/basic.log");
    EXPECT_NE(log.find("trackgym train: 1 actors"), std::string::npos) << method << "\n" << log;
  }
  EXPECT_EQ(ReadTextFile(dir_.path() + "/first.out").find("trackgym train: 1 actors"), std::string::npos);

  auto resumed = Launch("experiment --resume " + out_, dir_.path() + "/resumed.out");
  const auto code = resumed->Wait(300s);
  const std::string out = ReadTextFile(dir_.path() + "/resumed.out");
  ASSERT_TRUE(code.has_value()) << out;
  ASSERT_EQ(*code, 0) << out;
  EXPECT_EQ(LeftBehindShmFiles(shm_before, domains::kExperiment), std::vector<std::string>{});
  const std::string table = ReadTextFile(out_ + "/table.md");
  EXPECT_NE(table.find("Up to 2 runs trained at once"), std::string::npos) << "the total is not the wall clock\n"
                                                                           << table;
  for (const char* method : {"DD", "CNN"}) {
    EXPECT_TRUE(fs::exists(Run(method, "basic") + "/DONE")) << method;
    EXPECT_NE(table.find(std::string("| 120 | ") + method + " | "), std::string::npos) << table;
    EXPECT_NE(table.find(std::string("| ") + method + " | 3 | basic | 120 | "), std::string::npos) << table;
    const std::string log = ReadTextFile(out_ + "/runs/" + method + "/seed-3/basic.log");
    const size_t first_start = log.find("trackgym train: 1 actors");
    EXPECT_NE(log.find("trackgym train: 1 actors", first_start + 1), std::string::npos)
        << method << ": the resumed training appends to the same log\n" << log;
  }
}

TEST_F(ExperimentTest, SpecErrorsNameTheKeyAndTheFile) {
  const auto error = [&](const std::string& text) {
    WriteFile(spec_, text);
    auto run = Launch("experiment " + spec_ + " --dir " + out_, dir_.path() + "/bad.out");
    const auto code = run->Wait(60s);
    EXPECT_TRUE(code.has_value());
    EXPECT_EQ(code.value_or(-1), 2);
    return ReadTextFile(dir_.path() + "/bad.out");
  };
  const std::string stage = "stages:\n  - {name: basic, config: basic.yaml, max_episodes: 10}\n";
  std::string out = error("methods:\n  - {name: A, sett: []}\n" + stage);
  EXPECT_NE(out.find("methods[0].sett"), std::string::npos) << out;
  EXPECT_NE(out.find(spec_), std::string::npos) << out;
  out = error("methods:\n  - {name: A}\n" + stage +
              "  - {name: complex, config: complex.yaml, init_from: basci, max_episodes: 10}\n");
  EXPECT_NE(out.find("stages[1].init_from"), std::string::npos) << out;
  EXPECT_NE(out.find("names no earlier stage"), std::string::npos) << out;
  out = error("methods:\n  - {name: A}\nstages:\n  - {name: basic, config: basic.yaml, max_episodes: 10, marks: [5, 20]}\n");
  EXPECT_NE(out.find("stages[0].marks"), std::string::npos) << out;
  EXPECT_NE(out.find("above max_episodes"), std::string::npos) << out;
  out = error("methods:\n  - {name: A, set: [learner.gama=0.9]}\n" + stage);
  EXPECT_NE(out.find("learner.gama"), std::string::npos) << out;
  out = error("parallel: 0\nmethods:\n  - {name: A}\n" + stage);
  EXPECT_NE(out.find("parallel"), std::string::npos) << out;
  EXPECT_NE(out.find("must be in [1, 64]"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(out_ + "/spec.yaml")) << "nothing started";
}

// A method or stage that switches on the range-rate reading gets a network with one more input, as `trackgym
// train --set` gives it.
TEST_F(ExperimentTest, ARunConfigDerivesTheNetworksInputsFromItsOverrides) {
  WriteFile(spec_, "seeds: [3]\nstages:\n  - {name: basic, config: basic.yaml, max_episodes: 10}\n"
                   "  - {name: rate, config: basic.yaml, max_episodes: 10, set: [env.observation.range_rate=true]}\n"
                   "methods:\n  - {name: A}\n");
  const launcher::ExperimentSpec spec = launcher::LoadExperimentSpec(spec_);
  const run::RunConfig plain = launcher::ExperimentRunConfig(spec, spec.methods[0], spec.stages[0], 3, "");
  const run::RunConfig rate = launcher::ExperimentRunConfig(spec, spec.methods[0], spec.stages[1], 3, "");
  EXPECT_EQ(plain.model.vector_dim, sim::kFlightReadings);
  EXPECT_EQ(rate.model.vector_dim, sim::kFlightReadings + 1);
  EXPECT_EQ(rate.model.vector_scale.size(), size_t{sim::kFlightReadings + 1});
}

// A stage may change a key for every row, and a method that sets the key itself keeps its own value (the
// Paper_Reward row keeps the paper's reward where the complex stage adds a step cost).
TEST_F(ExperimentTest, AMethodsOwnSettingWinsOverItsStages) {
  WriteFile(spec_, "seeds: [3]\nstages:\n  - {name: basic, config: basic.yaml, max_episodes: 10}\n"
                   "  - {name: costly, config: basic.yaml, max_episodes: 10, set: [env.reward.step_cost=0.5,"
                   " learner.gamma=0.9]}\n"
                   "methods:\n  - {name: A}\n  - {name: Free, set: [env.reward.step_cost=0]}\n");
  const launcher::ExperimentSpec spec = launcher::LoadExperimentSpec(spec_);
  const auto config = [&](size_t method, size_t stage) {
    return launcher::ExperimentRunConfig(spec, spec.methods[method], spec.stages[stage], 3, "");
  };
  EXPECT_EQ(config(0, 0).env.reward.step_cost, 0.0);
  EXPECT_EQ(config(0, 1).env.reward.step_cost, 0.5) << "the stage's set applies";
  EXPECT_EQ(config(1, 1).env.reward.step_cost, 0.0) << "the method's set wins";
  EXPECT_EQ(config(1, 1).learner.gamma, 0.9) << "and the rest of the stage's set stays";
}

// The ETA paces each stage by its own done runs: the shipped grid's complex episodes take longer than its basic
// ones, and pacing a basic stage by a complex run's seconds per episode overstated the rest ~3-fold.
TEST(ExperimentEtaTest, PacesEachStageByItsOwnDoneRunsAndTheRestByAllOfThem) {
  using launcher::PlannedRun;
  EXPECT_EQ(launcher::RemainingExperimentSeconds({{"basic", 100, false, 0}}), 0) << "nothing to pace by";
  EXPECT_EQ(launcher::RemainingExperimentSeconds({{"basic", 100, true, 0}, {"basic", 100, false, 0}}), 0)
      << "a done run without a recorded time paces nothing";
  const std::vector<PlannedRun> grid{
      {"basic", 100, true, 200},    // 2 s per basic episode
      {"complex", 50, true, 400},   // 8 s per complex episode
      {"basic", 100, false, 0},     // 200 s
      {"basic", 100, false, 0},     // 200 s
      {"wide", 60, false, 0},       // no wide run done: by all, 600 s / 150 episodes → 240 s
  };
  EXPECT_NEAR(launcher::RemainingExperimentSeconds(grid), 200 + 200 + 240, 1e-9) << "one pace for all: 1,040 s";
}

// The shipped Table I spec loads with every run config of its grid, and its
// stages are what docs/table1.md says they are.
TEST_F(ExperimentTest, TheShippedTableISpecLoadsAsDocumented) {
  const launcher::ExperimentSpec spec =
      launcher::LoadExperimentSpec(std::string(TRACKGYM_SOURCE_DIR) + "/experiments/table1.yaml");
  ASSERT_EQ(spec.methods.size(), 7u);
  EXPECT_EQ(spec.methods[0].name, "Dueling_Double_Ours");
  ASSERT_EQ(spec.stages.size(), 3u);
  EXPECT_FALSE(spec.keep_replay);
  EXPECT_EQ(spec.parallel, 2);
  const auto config = [&](size_t stage) {
    return launcher::ExperimentRunConfig(spec, spec.methods[0], spec.stages[stage], 1,
                                         stage == 0 ? "" : "checkpoint-of-" + spec.stages[stage - 1].name);
  };
  const run::RunConfig basic = config(0), wide = config(1), complex = config(2);
  EXPECT_EQ(spec.stages[1].init_from, "basic");
  EXPECT_EQ(spec.stages[2].init_from, "basic_wide");
  EXPECT_EQ(basic.env.camera.supersampling, 1);
  EXPECT_FALSE(basic.training.curriculum.enabled);
  EXPECT_EQ(basic.actor.lower_level_share, 0.0);
  // basic_wide: from the basic task's geometry, in finer levels than the complex curriculum's, to complex
  // level 3's, in the basic scene with the complex camera; judged on that last level.
  EXPECT_EQ(wide.env.scene.kind, "basic");
  EXPECT_TRUE(wide.training.curriculum.enabled);
  const sim::CurriculumConfig& from = basic.env.curriculum;
  const sim::CurriculumConfig& to = wide.env.curriculum;
  const sim::CurriculumConfig& hardest = complex.env.curriculum;
  EXPECT_EQ(to.max_level, 6);
  EXPECT_EQ(wide.training.evaluation.level, to.max_level);
  EXPECT_EQ(wide.training.curriculum.raise_by_episodes.size(), static_cast<size_t>(to.max_level));
  EXPECT_LT(wide.training.curriculum.raise_by_episodes.back(), spec.stages[1].max_episodes);
  const auto at_top = [](const sim::CurriculumConfig& c, double start, double step) {
    return start + c.max_level * step;
  };
  EXPECT_EQ(to.min_distance, from.min_distance);
  EXPECT_EQ(to.max_distance, from.max_distance);
  EXPECT_EQ(to.bearing_deg, from.bearing_deg);
  EXPECT_EQ(to.altitude_offset, from.altitude_offset);  // v7's larger start did worse
  EXPECT_EQ(at_top(to, to.min_distance, to.min_distance_step),
            at_top(hardest, hardest.min_distance, hardest.min_distance_step));
  EXPECT_EQ(at_top(to, to.max_distance, to.distance_step), at_top(hardest, hardest.max_distance, hardest.distance_step));
  EXPECT_EQ(at_top(to, to.bearing_deg, to.bearing_step_deg),
            at_top(hardest, hardest.bearing_deg, hardest.bearing_step_deg));
  EXPECT_EQ(at_top(to, to.altitude_offset, to.altitude_step),
            at_top(hardest, hardest.altitude_offset, hardest.altitude_step));
  EXPECT_EQ(wide.env.camera.supersampling, 4);
  EXPECT_EQ(complex.env.camera.supersampling, 4);
  for (const run::RunConfig* stage : {&basic, &wide, &complex}) {
    // Every stage reads the range rate, so the network the basic stage trains is the one the others load.
    EXPECT_TRUE(stage->env.observation.range_rate);
    EXPECT_EQ(stage->model.vector_dim, sim::kFlightReadings + 1);
    // Two runs side by side, one learner thread each.
    EXPECT_EQ(stage->learner.threads, 1);
  }
  EXPECT_EQ(basic.env.max_steps, 100);
  EXPECT_EQ(wide.env.max_steps, complex.env.max_steps);
  for (const run::RunConfig* transferred : {&wide, &complex}) {
    EXPECT_EQ(transferred->replay.table.min_size_to_sample, 2000);
    EXPECT_EQ(transferred->actor.lower_level_share, 0.5);
    EXPECT_FALSE(transferred->training.init_from.empty());
  }
  // basic_wide learns its new levels at twice the rate the basic stage ended with; the complex stage goes on
  // at that one.
  EXPECT_EQ(wide.learner.learning_rate, 2 * basic.learner.learning_rate_final);
  EXPECT_EQ(wide.learner.learning_rate_final, wide.learner.learning_rate);
  EXPECT_EQ(complex.learner.learning_rate, basic.learner.learning_rate_final);
  EXPECT_EQ(complex.learner.learning_rate_final, basic.learner.learning_rate_final);
  EXPECT_EQ(complex.replay.table.samples_per_insert, 8);
  // Only the complex stage charges for time, in every row but the one with the paper's reward.
  EXPECT_EQ(basic.env.reward.step_cost, 0.0);
  EXPECT_EQ(wide.env.reward.step_cost, 0.0);
  EXPECT_EQ(complex.env.reward.step_cost, 0.5);
  for (const launcher::ExperimentMethod& method : spec.methods) {
    const run::RunConfig row = launcher::ExperimentRunConfig(spec, method, spec.stages[2], 1, "checkpoint-of-basic_wide");
    EXPECT_EQ(row.env.reward.step_cost, method.name == "Paper_Reward" ? 0.0 : 0.5) << method.name;
  }
}

TEST_F(ExperimentTest, InitFromANetworkThatDoesNotFitIsRefusedNamingBothShapes) {
  // A checkpoint of the tiny network, written the way a learner writes them.
  const auto tiny = LoadConfig<run::RunConfig>(dir_.path() + "/basic.yaml");
  const std::string checkpoint = dir_.path() + "/source/checkpoint-0";
  fs::create_directories(dir_.path() + "/source");
  ASSERT_TRUE(testing::SaveFreshCheckpoint(tiny.model, tiny.learner, checkpoint).ok());

  auto train = Launch("train --config " + dir_.path() + "/basic.yaml --set model.fc_size=64 --init-from " + checkpoint +
                          " --run-dir " + dir_.path() + "/run --duration 30s",
                      dir_.path() + "/train.out");
  const auto code = train->Wait(60s);
  const std::string out = ReadTextFile(dir_.path() + "/train.out");
  ASSERT_TRUE(code.has_value());
  EXPECT_NE(*code, 0) << out;
  EXPECT_NE(out.find("fc 32"), std::string::npos) << out;
  EXPECT_NE(out.find("fc 64"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir_.path() + "/run/logs/learner.log")) << "refused before anything started";
}

}  // namespace
}  // namespace trackgym::testing
