// R2d2Learner: burn-in, IS weights, priorities, target copies, checkpoints;
// the algorithm presets of Table I.
#include "trackgym/learner/r2d2_learner.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <tuple>

#include "child_process.h"
#include "learner_batches.h"
#include "small_disk.h"
#include "trackgym/common/checkpoint_directory.h"
#include "trackgym/common/config_error.h"
#include "trackgym/learner/load_policy.h"
#include "trackgym/policy/acting_policy.h"
#include "trackgym/learner/sequence_targets.h"
#include "trackgym/policy/network_weights.h"

namespace trackgym::learner {
namespace {

using testing::RandomBatch;
using testing::TinyLearning;
using testing::TinyModel;

// Every parameter of `network`, flattened into one tensor.
torch::Tensor ExportWeightsTensor(const policy::QNetwork& network) {
  std::vector<torch::Tensor> flat;
  for (const auto& p : network->parameters()) flat.push_back(p.detach().reshape({-1}));
  return torch::cat(flat);
}

TEST(AlgorithmPresetTest, TableIRowsSetWhatThePaperVaries) {
  LearningConfig learning;
  policy::ModelConfig model = TinyModel();
  learning.algorithm = "dqn_cnn";
  ApplyAlgorithmPreset(&learning, &model);
  EXPECT_FALSE(model.use_rgb);
  EXPECT_FALSE(model.use_vector);
  EXPECT_EQ(model.lstm_size, 0);
  EXPECT_FALSE(model.dueling);
  EXPECT_FALSE(learning.double_q);

  for (auto [name, dueling, double_q] : {std::tuple{"dqn", false, false}, std::tuple{"double", false, true},
                                          std::tuple{"dueling", true, false},
                                          std::tuple{"double_dueling", true, true}}) {
    LearningConfig l;
    policy::ModelConfig m = TinyModel();
    l.algorithm = name;
    ApplyAlgorithmPreset(&l, &m);
    EXPECT_EQ(m.dueling, dueling) << name;
    EXPECT_EQ(l.double_q, double_q) << name;
    EXPECT_GT(m.lstm_size, 0) << name;
    EXPECT_TRUE(m.use_rgb) << name;
    EXPECT_TRUE(m.use_vector) << name;
  }
}

TEST(R2d2LearnerTest, BurnInStepsContributeNoLoss) {
  torch::manual_seed(1);
  R2d2Learner learner(TinyModel(), TinyLearning());  // burn_in 2
  TrainingBatch batch = RandomBatch(TinyModel(), 4, 6, 2);
  const torch::Tensor td = learner.TdErrors(batch);
  ASSERT_EQ(td.size(1), 6);
  EXPECT_TRUE(torch::equal(td.slice(1, 0, 2), torch::zeros({4, 2}))) << "burn-in steps are not learned";
  batch.rewards.slice(1, 0, 2).fill_(1000);
  batch.actions.slice(1, 0, 2).fill_(3);
  EXPECT_TRUE(torch::equal(learner.TdErrors(batch), td));
  batch.rewards.select(1, 2).fill_(1000);  // the first learned step does count
  EXPECT_FALSE(torch::equal(learner.TdErrors(batch), td));
}

TEST(R2d2LearnerTest, ASequenceThatStartsAnEpisodeLearnsEveryStep) {
  torch::manual_seed(1);
  R2d2Learner learner(TinyModel(), TinyLearning());  // burn_in 2
  TrainingBatch batch = RandomBatch(TinyModel(), 3, 6, 2);
  batch.initial_state.h[1].zero_();  // an episode's first sequence carries the zero state
  batch.initial_state.c[1].zero_();
  batch.starts_episode = torch::tensor({false, true, false});
  EXPECT_TRUE(torch::equal(LearnedSteps(batch, 2).sum(1), torch::tensor({4.0f, 6.0f, 4.0f})));
  const torch::Tensor td = learner.TdErrors(batch);
  EXPECT_EQ(td[1].slice(0, 0, 2).abs().min().item<float>() > 0, true) << td;
  EXPECT_TRUE(torch::equal(td[0].slice(0, 0, 2), torch::zeros({2})));
  // Its Q-values are those of the same sequence without burn-in.
  LearningConfig no_burn_in = TinyLearning();
  no_burn_in.burn_in = 0;
  torch::manual_seed(1);
  R2d2Learner same(TinyModel(), no_burn_in);  // the same initial weights
  ASSERT_EQ(policy::ExportWeights(same.online()).bytes, policy::ExportWeights(learner.online()).bytes);
  EXPECT_TRUE(torch::allclose(same.TdErrors(batch)[1], td[1], 1e-5, 1e-6));

  // Its burn-in steps alone move the weights; another sequence's do not.
  batch.mask.slice(1, 2).zero_();
  const auto before = policy::ExportWeights(learner.online()).bytes;
  batch.starts_episode = torch::tensor({false, false, false});
  EXPECT_EQ(learner.Update(batch).grad_norm, 0.0);
  EXPECT_EQ(policy::ExportWeights(learner.online()).bytes, before);
  batch.starts_episode = torch::tensor({false, true, false});
  const UpdateResult result = learner.Update(batch);
  EXPECT_GT(result.grad_norm, 0.0);
  EXPECT_EQ(result.learned_steps, 2);
  EXPECT_NE(policy::ExportWeights(learner.online()).bytes, before);
}

TEST(R2d2LearnerTest, WithoutAnLstmThereIsNothingToBurnInAndEveryStepIsLearned) {
  policy::ModelConfig model = TinyModel();
  model.lstm_size = 0;
  R2d2Learner learner(model, TinyLearning());  // burn_in 2, ignored
  const torch::Tensor td = learner.TdErrors(RandomBatch(model, 3, 6, 2));
  EXPECT_GT(td.slice(1, 0, 2).abs().min().item<float>(), 0) << td;
}

TEST(R2d2LearnerTest, RewardScaleMultipliesTheRewardsInTheTargets) {
  torch::manual_seed(1);
  LearningConfig learning = TinyLearning();
  learning.burn_in = 0;
  R2d2Learner learner(TinyModel(), learning);
  TrainingBatch batch = RandomBatch(TinyModel(), 3, 4, 2);
  batch.discounts.zero_();  // one-step targets: y = s·r
  batch.ends.fill_(1);
  const torch::Tensor unscaled = learner.TdErrors(batch);
  learning.reward_scale = 0.01;
  torch::manual_seed(1);
  R2d2Learner scaled(TinyModel(), learning);  // the same initial weights
  const torch::Tensor q_taken = batch.rewards - unscaled;
  EXPECT_TRUE(torch::allclose(scaled.TdErrors(batch), 0.01 * batch.rewards - q_taken, 1e-5, 1e-6));
}

// The basic task pays +100 for an interception at the last step of a
// sequence (burn-in before it). Learned in hundredths (a value of 1), the
// network fits it within 600 updates; the same reward in R2D2's rescaled
// units (h(100) = 9.05) is still mostly unlearned after 1,200: what
// learner.reward_scale is for.
TEST(R2d2LearnerTest, ATerminalRewardLearnedInHundredthsIsFitAndInRescaledUnitsIsNot) {
  auto terminal_error = [](bool value_rescaling, double reward_scale, int updates) {
    torch::manual_seed(1);
    LearningConfig learning = TinyLearning();
    learning.learning_rate = 2.5e-4;
    learning.n_step = 3;
    learning.target_update_period = 20;
    learning.value_rescaling = value_rescaling;
    learning.reward_scale = reward_scale;
    R2d2Learner learner(TinyModel(), learning);
    TrainingBatch batch = RandomBatch(TinyModel(), 8, 6, 2);
    batch.rewards.zero_();
    batch.rewards.select(1, 5).fill_(100);
    batch.discounts.select(1, 5).zero_();
    batch.ends.select(1, 5).fill_(1);
    for (int i = 0; i < updates; ++i) learner.Update(batch);
    // Relative to the target the terminal step has: 1, or h(100).
    const double target = value_rescaling ? ValueRescale(torch::tensor(100.0), learning.rescaling_epsilon).item<double>()
                                          : 100 * reward_scale;
    return learner.TdErrors(batch).select(1, 5).abs().max().item<double>() / target;
  };
  EXPECT_LT(terminal_error(false, 0.01, 600), 0.1);
  EXPECT_GT(terminal_error(true, 1.0, 1200), 0.5);
}

TEST(R2d2LearnerTest, LearningRateFallsLinearlyToItsFinalValueThenStays) {
  LearningConfig learning = TinyLearning();
  learning.learning_rate = 1e-3;
  learning.learning_rate_final = 1e-4;
  learning.learning_rate_decay_updates = 4;
  R2d2Learner learner(TinyModel(), learning);
  const TrainingBatch batch = RandomBatch(TinyModel(), 2, 6, 4);
  const double expected[] = {1e-3, 7.75e-4, 5.5e-4, 3.25e-4, 1e-4, 1e-4};
  for (double lr : expected) EXPECT_NEAR(learner.Update(batch).learning_rate, lr, 1e-12);
}

TEST(R2d2LearnerTest, WarmUpRisesLinearlyToTheScheduleThenFollowsIt) {
  LearningConfig learning = TinyLearning();
  learning.learning_rate = 1e-3;
  learning.learning_rate_final = 1e-4;
  learning.learning_rate_decay_updates = 4;
  learning.learning_rate_warmup_updates = 2;
  R2d2Learner learner(TinyModel(), learning);
  const TrainingBatch batch = RandomBatch(TinyModel(), 2, 6, 4);
  const double expected[] = {0.5 * 1e-3, 7.75e-4, 5.5e-4, 3.25e-4, 1e-4};
  for (double lr : expected) EXPECT_NEAR(learner.Update(batch).learning_rate, lr, 1e-12);
  learning.learning_rate_warmup_updates = -1;
  EXPECT_THROW(learning.Validate(), trackgym::ConfigError);
}

TEST(R2d2LearnerTest, Bfloat16PassesGiveTheFloat32ValuesWithinBfloat16Precision) {
  torch::manual_seed(3);
  LearningConfig float32 = TinyLearning(), bfloat16 = TinyLearning();
  bfloat16.precision = "bfloat16";
  R2d2Learner a(TinyModel(), float32);
  torch::manual_seed(3);
  R2d2Learner b(TinyModel(), bfloat16);
  const TrainingBatch batch = RandomBatch(TinyModel(), 4, 6, 5);
  const torch::Tensor ta = a.TdErrors(batch), tb = b.TdErrors(batch);
  EXPECT_EQ(tb.dtype(), torch::kFloat);
  EXPECT_FALSE(torch::equal(ta, tb)) << "the passes did run in bfloat16";
  // bfloat16 keeps 8 significant bits: a few parts in a thousand per layer.
  EXPECT_TRUE(torch::allclose(ta, tb, 0.05, 0.05)) << (ta - tb).abs().max();
  const UpdateResult r = b.Update(batch);
  EXPECT_TRUE(std::isfinite(r.loss));
  EXPECT_GT(r.grad_norm, 0);
}

TEST(R2d2LearnerTest, ThePolicyIsTheMovingAverageOfTheOnlineWeights) {
  LearningConfig learning = TinyLearning();
  learning.policy_averaging = 0.25;
  R2d2Learner learner(TinyModel(), learning);
  const TrainingBatch batch = RandomBatch(TinyModel(), 2, 6, 4);
  torch::Tensor expected = ExportWeightsTensor(learner.online());
  for (int i = 0; i < 3; ++i) {
    learner.Update(batch);
    expected = expected + 0.25 * (ExportWeightsTensor(learner.online()) - expected);
  }
  EXPECT_TRUE(torch::allclose(ExportWeightsTensor(learner.policy()), expected, 1e-5, 1e-7));
  EXPECT_FALSE(torch::equal(ExportWeightsTensor(learner.policy()), ExportWeightsTensor(learner.online())));
  R2d2Learner plain(TinyModel(), TinyLearning());
  EXPECT_EQ(plain.policy().get(), plain.online().get()) << "without averaging the policy is the online network";
}

TEST(R2d2LearnerTest, LossIsTheImportanceWeightedMeanAndPrioritiesFollowEta) {
  torch::manual_seed(1);
  LearningConfig learning = TinyLearning();
  R2d2Learner learner(TinyModel(), learning);
  TrainingBatch batch = RandomBatch(TinyModel(), 3, 6, 3);
  batch.is_weights = torch::tensor({1.0f, 0.25f, 0.0f});
  batch.mask[0].slice(0, 4).zero_();  // padding at the end of sequence 0
  const torch::Tensor td = learner.TdErrors(batch);
  const torch::Tensor mask = LearnedSteps(batch, learning.burn_in);
  const torch::Tensor per_sequence = SequenceHuberLoss(td, mask, learning.huber_delta);
  const double expected_loss = ((batch.is_weights * per_sequence).sum() / 3).item<double>();
  const torch::Tensor expected_priorities = SequencePriorities(td, mask, 0.9);

  const UpdateResult result = learner.Update(batch);
  EXPECT_NEAR(result.loss, expected_loss, 1e-6);
  ASSERT_EQ(result.priorities.size(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(result.priorities[i], expected_priorities[i].item<double>(), 1e-6);
  EXPECT_EQ(result.update, 1);
}

TEST(R2d2LearnerTest, TargetNetworkIsCopiedEveryKUpdates) {
  LearningConfig learning = TinyLearning();
  learning.target_update_period = 3;
  R2d2Learner learner(TinyModel(), learning);
  const TrainingBatch batch = RandomBatch(TinyModel(), 2, 6, 4);
  const auto target_before = policy::ExportWeights(learner.target()).bytes;
  EXPECT_FALSE(learner.Update(batch).target_updated);
  EXPECT_FALSE(learner.Update(batch).target_updated);
  EXPECT_EQ(policy::ExportWeights(learner.target()).bytes, target_before);
  EXPECT_TRUE(learner.Update(batch).target_updated);
  EXPECT_EQ(policy::ExportWeights(learner.target()).bytes, policy::ExportWeights(learner.online()).bytes);
}

class CheckpointTest : public ::testing::Test {
 protected:
  std::string Path(const std::string& name) const { return dir_.path() + "/" + name; }
  static LearningConfig Averaging() {
    LearningConfig averaging = TinyLearning();
    averaging.policy_averaging = 0.3;
    return averaging;
  }
  // Three updates of `averaged` (made with Averaging()) and `plain` on one
  // batch, then checkpoints "averaged" and "plain".
  void UpdateAndSave(R2d2Learner& averaged, R2d2Learner& plain) {
    torch::manual_seed(8);
    const TrainingBatch batch = RandomBatch(TinyModel(), 2, 6, 8);
    for (int i = 0; i < 3; ++i) {
      averaged.Update(batch);
      plain.Update(batch);
    }
    ASSERT_NE(policy::ExportWeights(averaged.policy()).bytes, policy::ExportWeights(averaged.online()).bytes);
    ASSERT_TRUE(averaged.SaveCheckpoint(Path("averaged")).ok());
    ASSERT_TRUE(plain.SaveCheckpoint(Path("plain")).ok());
  }
  trackgym::testing::TempDir dir_;
};

TEST_F(CheckpointTest, ResumingContinuesBitExact) {
  torch::manual_seed(5);
  LearningConfig learning = TinyLearning();
  learning.policy_averaging = 0.1;
  R2d2Learner a(TinyModel(), learning);
  const TrainingBatch b1 = RandomBatch(TinyModel(), 2, 6, 6), b2 = RandomBatch(TinyModel(), 2, 6, 7);
  for (int i = 0; i < 3; ++i) a.Update(b1);
  ASSERT_TRUE(a.SaveCheckpoint(Path("ckpt")).ok());

  torch::manual_seed(99);  // a fresh learner with other weights
  R2d2Learner b(TinyModel(), learning);
  ASSERT_TRUE(b.LoadCheckpoint(Path("ckpt")).ok());
  EXPECT_EQ(b.updates(), 3);
  EXPECT_EQ(policy::ExportWeights(b.online()).bytes, policy::ExportWeights(a.online()).bytes);
  EXPECT_EQ(policy::ExportWeights(b.target()).bytes, policy::ExportWeights(a.target()).bytes);
  EXPECT_EQ(policy::ExportWeights(b.policy()).bytes, policy::ExportWeights(a.policy()).bytes) << "the averaged policy too";
  for (int i = 0; i < 2; ++i) {
    const UpdateResult ra = a.Update(b2), rb = b.Update(b2);
    EXPECT_EQ(ra.loss, rb.loss);
  }
  EXPECT_EQ(policy::ExportWeights(b.online()).bytes, policy::ExportWeights(a.online()).bytes) << "optimizer state restored";
  EXPECT_EQ(policy::ExportWeights(b.policy()).bytes, policy::ExportWeights(a.policy()).bytes);
}

TEST_F(CheckpointTest, AFullDiskLeavesNoBrokenCheckpointAndNoTemporaryFiles) {
  if (::geteuid() != 0) GTEST_SKIP() << "needs root to mount a small tmpfs";
  trackgym::testing::SmallDisk disk(Path("disk"), "64k");  // a tiny learner's checkpoint needs ~150 KB
  ASSERT_TRUE(disk.mounted()) << std::strerror(errno);
  R2d2Learner a(TinyModel(), TinyLearning());
  a.Update(RandomBatch(TinyModel(), 2, 6, 8));
  const Status full = a.SaveCheckpoint(Path("disk") + "/checkpoint-1");
  EXPECT_EQ(full.code(), StatusCode::kInternal);
  EXPECT_NE(full.message().find("No space left on device"), std::string::npos) << full.ToString();
  EXPECT_TRUE(std::filesystem::is_empty(Path("disk"))) << "no checkpoint and no temporary directory left";

  ASSERT_TRUE(disk.Resize("4m"));
  ASSERT_TRUE(a.SaveCheckpoint(Path("disk") + "/checkpoint-1").ok()) << "space again: written";
  R2d2Learner b(TinyModel(), TinyLearning());
  ASSERT_TRUE(b.LoadCheckpoint(Path("disk") + "/checkpoint-1").ok());
  EXPECT_EQ(policy::ExportWeights(b.online()).bytes, policy::ExportWeights(a.online()).bytes);
}

TEST_F(CheckpointTest, TruncatedCorruptOrIncompleteCheckpointsAreRefused) {
  R2d2Learner a(TinyModel(), TinyLearning());
  a.Update(RandomBatch(TinyModel(), 2, 6, 8));
  ASSERT_TRUE(a.SaveCheckpoint(Path("good")).ok());
  R2d2Learner b(TinyModel(), TinyLearning());
  const auto before = policy::ExportWeights(b.online()).bytes;

  for (const char* name : {"truncated", "corrupt", "incomplete"}) {
    std::filesystem::copy(Path("good"), Path(name));
  }
  std::filesystem::resize_file(Path("truncated") + "/online.pt",
                               std::filesystem::file_size(Path("truncated") + "/online.pt") / 2);
  {
    std::fstream f(Path("corrupt") + "/optimizer.pt", std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(100);
    f.put('\x7f');
  }
  std::filesystem::remove(Path("incomplete") + "/MANIFEST");  // as if the writer died before the end

  const Status truncated = b.LoadCheckpoint(Path("truncated"));
  EXPECT_EQ(truncated.code(), StatusCode::kDataLoss);
  EXPECT_NE(truncated.message().find("online.pt"), std::string::npos) << truncated.ToString();
  EXPECT_EQ(b.LoadCheckpoint(Path("corrupt")).code(), StatusCode::kDataLoss);
  const Status incomplete = b.LoadCheckpoint(Path("incomplete"));
  EXPECT_EQ(incomplete.code(), StatusCode::kDataLoss);
  EXPECT_NE(incomplete.message().find("incomplete"), std::string::npos);
  EXPECT_EQ(policy::ExportWeights(b.online()).bytes, before) << "a refused checkpoint changes nothing";
  EXPECT_TRUE(b.LoadCheckpoint(Path("good")).ok());
}

TEST_F(CheckpointTest, ResumeFallsBackToTheNewestCheckpointThatLoads) {
  std::filesystem::create_directories(Path("run"));
  R2d2Learner a(TinyModel(), TinyLearning());
  a.Update(RandomBatch(TinyModel(), 2, 6, 8));
  ASSERT_TRUE(a.SaveCheckpoint(Path("run/checkpoint-1")).ok());
  const auto first = policy::ExportWeights(a.online()).bytes;
  a.Update(RandomBatch(TinyModel(), 2, 6, 9));
  ASSERT_TRUE(a.SaveCheckpoint(Path("run/checkpoint-2")).ok());
  std::filesystem::resize_file(Path("run/checkpoint-2/online.pt"), 100);  // bit rot after it was published

  R2d2Learner b(TinyModel(), TinyLearning());
  Status refused;
  const std::string loaded = LoadNewestCheckpoint(
      Path("run"), "MANIFEST", [&](const std::string& path) { return b.LoadCheckpoint(path); }, &refused);
  EXPECT_EQ(loaded, Path("run/checkpoint-1"));
  EXPECT_EQ(refused.code(), StatusCode::kDataLoss);
  EXPECT_NE(refused.message().find("online.pt"), std::string::npos) << refused.ToString();
  EXPECT_EQ(policy::ExportWeights(b.online()).bytes, first);
  EXPECT_EQ(b.updates(), 1);

  std::filesystem::resize_file(Path("run/checkpoint-1/online.pt"), 100);
  EXPECT_EQ(LoadNewestCheckpoint(Path("run"), "MANIFEST", [&](const std::string& path) { return b.LoadCheckpoint(path); }),
            "");
}

TEST_F(CheckpointTest, AnotherArchitectureIsRefused) {
  R2d2Learner a(TinyModel(), TinyLearning());
  ASSERT_TRUE(a.SaveCheckpoint(Path("ckpt")).ok());
  policy::ModelConfig other = TinyModel();
  other.lstm_size = 16;
  R2d2Learner b(other, TinyLearning());
  EXPECT_EQ(b.LoadCheckpoint(Path("ckpt")).code(), StatusCode::kInvalidArgument);
}

TEST_F(CheckpointTest, LoadPolicyActsWithTheAveragedWeightsOrWithoutAveragingTheOnlineOnes) {
  R2d2Learner averaged(TinyModel(), Averaging());
  R2d2Learner plain(TinyModel(), TinyLearning());
  ASSERT_NO_FATAL_FAILURE(UpdateAndSave(averaged, plain));

  LoadedPolicy loaded;
  ASSERT_TRUE(LoadPolicy(Path("averaged"), TinyModel(), 1, &loaded).ok());
  EXPECT_EQ(loaded.updates, 3);
  EXPECT_EQ(policy::ExportWeights(loaded.policy->network()).bytes, policy::ExportWeights(averaged.policy()).bytes);
  ASSERT_TRUE(LoadPolicy(Path("plain"), TinyModel(), 1, &loaded).ok());
  EXPECT_EQ(policy::ExportWeights(loaded.policy->network()).bytes, policy::ExportWeights(plain.online()).bytes);
}

TEST_F(CheckpointTest, LoadPolicyRefusesAnotherNetworkAndABrokenCheckpoint) {
  R2d2Learner learner(TinyModel(), TinyLearning());
  ASSERT_TRUE(learner.SaveCheckpoint(Path("ckpt")).ok());
  policy::ModelConfig other = TinyModel();
  other.fc_size = 24;
  LoadedPolicy loaded;
  const Status refused = LoadPolicy(Path("ckpt"), other, 1, &loaded);
  EXPECT_EQ(refused.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(refused.message().find("fc 16"), std::string::npos) << refused.ToString();
  EXPECT_NE(refused.message().find("fc 24"), std::string::npos) << refused.ToString();
  EXPECT_EQ(loaded.policy, nullptr);
  std::filesystem::resize_file(Path("ckpt/online.pt"), 100);
  EXPECT_EQ(LoadPolicy(Path("ckpt"), TinyModel(), 1, &loaded).code(), StatusCode::kDataLoss);
  EXPECT_EQ(loaded.policy, nullptr);
}

TEST_F(CheckpointTest, WeightsAloneTransferToANewRun) {
  R2d2Learner basic(TinyModel(), TinyLearning());
  basic.Update(RandomBatch(TinyModel(), 2, 6, 9));
  LearningConfig complex = TinyLearning();
  complex.learning_rate = 3e-4;  // a new run, other hyper-parameters, same network
  R2d2Learner transfer(TinyModel(), complex);
  ASSERT_TRUE(policy::ImportWeights(policy::ExportWeights(basic.online()), transfer.online()).ok());
  EXPECT_EQ(policy::ExportWeights(transfer.online()).bytes, policy::ExportWeights(basic.online()).bytes);
  EXPECT_EQ(transfer.updates(), 0);
}

TEST_F(CheckpointTest, TransferStartsFromThePolicyTheCheckpointIsEvaluatedWith) {
  R2d2Learner averaged(TinyModel(), Averaging());
  R2d2Learner plain(TinyModel(), TinyLearning());
  ASSERT_NO_FATAL_FAILURE(UpdateAndSave(averaged, plain));
  const auto evaluated = policy::ExportWeights(averaged.policy()).bytes;

  // From a run with averaging: its average is online, target and average of the new run.
  R2d2Learner from_averaged(TinyModel(), Averaging());
  ASSERT_TRUE(from_averaged.LoadWeights(Path("averaged")).ok());
  EXPECT_EQ(policy::ExportWeights(from_averaged.online()).bytes, evaluated);
  EXPECT_EQ(policy::ExportWeights(from_averaged.target()).bytes, evaluated);
  EXPECT_EQ(policy::ExportWeights(from_averaged.policy()).bytes, evaluated);
  EXPECT_EQ(from_averaged.updates(), 0);
  // From a run without: its online and target networks.
  R2d2Learner from_plain(TinyModel(), Averaging());
  ASSERT_TRUE(from_plain.LoadWeights(Path("plain")).ok());
  EXPECT_EQ(policy::ExportWeights(from_plain.online()).bytes, policy::ExportWeights(plain.online()).bytes);
  EXPECT_EQ(policy::ExportWeights(from_plain.target()).bytes, policy::ExportWeights(plain.target()).bytes);
  EXPECT_EQ(policy::ExportWeights(from_plain.policy()).bytes, policy::ExportWeights(plain.online()).bytes);
}

}  // namespace
}  // namespace trackgym::learner
