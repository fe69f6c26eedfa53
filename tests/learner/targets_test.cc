// The sequence-learning equations against hand computations.
#include "trackgym/learner/sequence_targets.h"

#include <gtest/gtest.h>

namespace trackgym::learner {
namespace {

torch::Tensor Row(std::vector<float> v) { return torch::tensor(v).unsqueeze(0); }

void ExpectRow(const torch::Tensor& actual, std::vector<float> expected) {
  ASSERT_EQ(actual.size(1), static_cast<int64_t>(expected.size()));
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_NEAR(actual[0][i].item<float>(), expected[i], 1e-5) << "t = " << i;
  }
}

// γ = 0.5, n = 3, rewards 1..5, V(s_0..s_5) = 10..60.
const torch::Tensor kRewards = Row({1, 2, 3, 4, 5});
const torch::Tensor kValues = Row({10, 20, 30, 40, 50, 60});

TEST(NStepTargetsTest, TerminalInsideTheSequenceStopsSumAndBootstrap) {
  // Terminated at t = 2 (d = 0, end = 1).
  const auto y = NStepTargets(kRewards, Row({1, 1, 0, 1, 1}), Row({0, 0, 1, 0, 0}), kValues, 0.5, 3);
  // t0: 1 + .5·2 + .25·3 (terminal: no bootstrap)      = 2.75
  // t1: 2 + .5·3                                        = 3.5
  // t2: 3                                               = 3
  // t3: 4 + .5·5 + .25·V5 (sequence ends)               = 21.5
  // t4: 5 + .5·V5                                       = 35
  ExpectRow(y, {2.75f, 3.5f, 3.0f, 21.5f, 35.0f});
}

TEST(NStepTargetsTest, TruncationBootstrapsFromTheFinalObservation) {
  // Truncated at t = 2 (d = 1, end = 1): bootstrap from s_3, never beyond.
  const auto y = NStepTargets(kRewards, Row({1, 1, 1, 1, 1}), Row({0, 0, 1, 0, 0}), kValues, 0.5, 3);
  // t0: 1 + .5·2 + .25·3 + .125·V3 = 7.75; t1: 2 + .5·3 + .25·V3 = 13.5; t2: 3 + .5·V3 = 23
  ExpectRow(y.slice(1, 0, 3), {7.75f, 13.5f, 23.0f});
}

TEST(NStepTargetsTest, OneStepWithoutEndsIsTheBellmanTarget) {
  const auto y = NStepTargets(kRewards, Row({1, 1, 1, 1, 1}), Row({0, 0, 0, 0, 0}), kValues, 0.9, 1);
  ExpectRow(y, {1 + 0.9f * 20, 2 + 0.9f * 30, 3 + 0.9f * 40, 4 + 0.9f * 50, 5 + 0.9f * 60});
}

TEST(BootstrapValuesTest, DoubleQLetsTheOnlineNetPickAndTheTargetNetEvaluate) {
  const torch::Tensor online = torch::tensor({1.0f, 5.0f, 2.0f}).view({1, 1, 3});
  const torch::Tensor target = torch::tensor({4.0f, 3.0f, 9.0f}).view({1, 1, 3});
  EXPECT_EQ(BootstrapValues(online, target, true).item<float>(), 3.0f);   // argmax online = 1
  EXPECT_EQ(BootstrapValues(online, target, false).item<float>(), 9.0f);  // max target
}

TEST(ValueRescaleTest, InverseUndoesTheRescaling) {
  const torch::Tensor x = torch::linspace(-300, 300, 61, torch::kDouble);
  EXPECT_TRUE(torch::allclose(InverseValueRescale(ValueRescale(x, 1e-3), 1e-3), x, 1e-9, 1e-6));
  EXPECT_NEAR(ValueRescale(torch::tensor({3.0}, torch::kDouble), 0)[0].item<double>(), 1.0, 1e-12);  // √4 − 1
}

TEST(PrioritiesTest, EtaMixesMaxAndMeanOverValidSteps) {
  const torch::Tensor td = torch::tensor({{1.0f, -4.0f, 2.0f, 100.0f}});
  const torch::Tensor mask = torch::tensor({{1.0f, 1.0f, 1.0f, 0.0f}});  // last step is padding
  // 0.9·4 + 0.1·(1 + 4 + 2)/3
  EXPECT_NEAR(SequencePriorities(td, mask, 0.9)[0].item<float>(), 0.9 * 4 + 0.1 * 7.0 / 3, 1e-5);
}

TEST(HuberLossTest, QuadraticInsideDeltaLinearOutsideMeanOverValidSteps) {
  const torch::Tensor td = torch::tensor({{0.5f, -3.0f, 7.0f}});
  const torch::Tensor mask = torch::tensor({{1.0f, 1.0f, 0.0f}});
  // (0.125 + (0.5 + 2)) / 2
  EXPECT_NEAR(SequenceHuberLoss(td, mask, 1.0)[0].item<float>(), (0.125 + 2.5) / 2, 1e-6);
}

}  // namespace
}  // namespace trackgym::learner
