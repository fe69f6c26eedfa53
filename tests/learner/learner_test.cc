// R2d2Learner: burn-in, IS weights, priorities, target copies, checkpoints.
#include "trackgym/learner/r2d2_learner.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "child_process.h"
#include "learner_batches.h"
#include "trackgym/learner/sequence_targets.h"
#include "trackgym/learner/weights_blob.h"

namespace trackgym::learner {
namespace {

using testing::RandomBatch;
using testing::TinyLearning;
using testing::TinyModel;

TEST(R2d2LearnerTest, BurnInStepsContributeNoLoss) {
  torch::manual_seed(1);
  R2d2Learner learner(TinyModel(), TinyLearning());  // burn_in 2
  TrainingBatch batch = RandomBatch(TinyModel(), 4, 6, 2);
  const torch::Tensor td = learner.TdErrors(batch);
  EXPECT_EQ(td.size(1), 4) << "T − burn_in learned steps";
  batch.rewards.slice(1, 0, 2).fill_(1000);
  batch.actions.slice(1, 0, 2).fill_(3);
  EXPECT_TRUE(torch::equal(learner.TdErrors(batch), td));
  batch.rewards.select(1, 2).fill_(1000);  // the first learned step does count
  EXPECT_FALSE(torch::equal(learner.TdErrors(batch), td));
}

TEST(R2d2LearnerTest, LossIsTheImportanceWeightedMeanAndPrioritiesFollowEta) {
  torch::manual_seed(1);
  LearningConfig learning = TinyLearning();
  R2d2Learner learner(TinyModel(), learning);
  TrainingBatch batch = RandomBatch(TinyModel(), 3, 6, 3);
  batch.is_weights = torch::tensor({1.0f, 0.25f, 0.0f});
  batch.mask[0].slice(0, 4).zero_();  // padding at the end of sequence 0
  const torch::Tensor td = learner.TdErrors(batch);
  const torch::Tensor mask = batch.mask.slice(1, learning.burn_in);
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
  const auto target_before = ExportWeights(learner.target()).bytes;
  EXPECT_FALSE(learner.Update(batch).target_updated);
  EXPECT_FALSE(learner.Update(batch).target_updated);
  EXPECT_EQ(ExportWeights(learner.target()).bytes, target_before);
  EXPECT_TRUE(learner.Update(batch).target_updated);
  EXPECT_EQ(ExportWeights(learner.target()).bytes, ExportWeights(learner.online()).bytes);
}

class CheckpointTest : public ::testing::Test {
 protected:
  std::string Path(const std::string& name) const { return dir_.path() + "/" + name; }
  trackgym::testing::TempDir dir_;
};

TEST_F(CheckpointTest, ResumingContinuesBitExact) {
  torch::manual_seed(5);
  R2d2Learner a(TinyModel(), TinyLearning());
  const TrainingBatch b1 = RandomBatch(TinyModel(), 2, 6, 6), b2 = RandomBatch(TinyModel(), 2, 6, 7);
  for (int i = 0; i < 3; ++i) a.Update(b1);
  ASSERT_TRUE(a.SaveCheckpoint(Path("ckpt")).ok());

  torch::manual_seed(99);  // a fresh learner with other weights
  R2d2Learner b(TinyModel(), TinyLearning());
  ASSERT_TRUE(b.LoadCheckpoint(Path("ckpt")).ok());
  EXPECT_EQ(b.updates(), 3);
  EXPECT_EQ(ExportWeights(b.online()).bytes, ExportWeights(a.online()).bytes);
  EXPECT_EQ(ExportWeights(b.target()).bytes, ExportWeights(a.target()).bytes);
  for (int i = 0; i < 2; ++i) {
    const UpdateResult ra = a.Update(b2), rb = b.Update(b2);
    EXPECT_EQ(ra.loss, rb.loss);
  }
  EXPECT_EQ(ExportWeights(b.online()).bytes, ExportWeights(a.online()).bytes) << "optimizer state restored";
}

TEST_F(CheckpointTest, TruncatedCorruptOrIncompleteCheckpointsAreRefused) {
  R2d2Learner a(TinyModel(), TinyLearning());
  a.Update(RandomBatch(TinyModel(), 2, 6, 8));
  ASSERT_TRUE(a.SaveCheckpoint(Path("good")).ok());
  R2d2Learner b(TinyModel(), TinyLearning());
  const auto before = ExportWeights(b.online()).bytes;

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
  EXPECT_EQ(ExportWeights(b.online()).bytes, before) << "a refused checkpoint changes nothing";
  EXPECT_TRUE(b.LoadCheckpoint(Path("good")).ok());
}

TEST_F(CheckpointTest, AnotherArchitectureIsRefused) {
  R2d2Learner a(TinyModel(), TinyLearning());
  ASSERT_TRUE(a.SaveCheckpoint(Path("ckpt")).ok());
  ModelConfig other = TinyModel();
  other.lstm_size = 16;
  R2d2Learner b(other, TinyLearning());
  EXPECT_EQ(b.LoadCheckpoint(Path("ckpt")).code(), StatusCode::kInvalidArgument);
}

TEST_F(CheckpointTest, WeightsAloneTransferToANewRun) {
  R2d2Learner basic(TinyModel(), TinyLearning());
  basic.Update(RandomBatch(TinyModel(), 2, 6, 9));
  LearningConfig complex = TinyLearning();
  complex.learning_rate = 3e-4;  // a new run, other hyper-parameters, same network
  R2d2Learner transfer(TinyModel(), complex);
  ASSERT_TRUE(ImportWeights(ExportWeights(basic.online()), transfer.online()).ok());
  EXPECT_EQ(ExportWeights(transfer.online()).bytes, ExportWeights(basic.online()).bytes);
  EXPECT_EQ(transfer.updates(), 0);
}

}  // namespace
}  // namespace trackgym::learner
