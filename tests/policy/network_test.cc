// The Q-network, its variants, the weights blob and the acting API.
#include <gtest/gtest.h>

#include "policy_inputs.h"
#include "trackgym/policy/acting_policy.h"
#include "trackgym/policy/q_network.h"
#include "trackgym/policy/network_weights.h"

namespace trackgym::policy {
namespace {

using testing::RandomInput;
using testing::RandomState;
using testing::TinyModel;

TEST(DuelingTest, MeanAdvantageIsZeroPerSampleWhateverTheRestOfTheBatch) {
  torch::manual_seed(1);
  const torch::Tensor value = torch::randn({5, 3, 1}), advantage = torch::randn({5, 3, 6}) * 10;
  const torch::Tensor q = DuelingAggregate(value, advantage);
  EXPECT_TRUE(torch::allclose((q - value).mean(-1), torch::zeros({5, 3}), 0, 1e-5));
  // Changing other samples leaves sample 0 alone (the reference code centred over the batch).
  torch::Tensor other = advantage.clone();
  other.slice(0, 1, 5).mul_(-7).add_(3);
  EXPECT_TRUE(torch::equal(DuelingAggregate(value, other)[0], q[0]));
}

TEST(QNetworkTest, EachSampleIsIndependentOfItsBatch) {
  torch::manual_seed(2);
  QNetwork net(TinyModel());
  const NetworkInput observations = RandomInput(TinyModel(), 3, 5);
  const RecurrentState state = RandomState(TinyModel(), 3);
  const torch::Tensor together = net->forward(observations, state).first;
  NetworkInput first;
  first.depth = observations.depth.slice(0, 0, 1);
  first.rgb = observations.rgb.slice(0, 0, 1);
  first.vector = observations.vector.slice(0, 0, 1);
  const torch::Tensor alone = net->forward(first, {state.h.slice(0, 0, 1), state.c.slice(0, 0, 1)}).first;
  EXPECT_TRUE(torch::allclose(together[0], alone[0], 1e-5, 1e-6));
  EXPECT_EQ(together.sizes(), (std::vector<int64_t>{3, 5, 6}));
}

TEST(QNetworkTest, AnObservationSeesOnlyItsOwnFrameStack) {
  ModelConfig model = TinyModel();
  model.lstm_size = 0;  // no memory: Q(s_t) depends on frames t .. t+K−1 and vector t only
  QNetwork net(model);
  torch::manual_seed(3);
  NetworkInput observations = RandomInput(model, 1, 7);
  const torch::Tensor before = net->forward(observations, {}).first;
  observations.depth[0][0].fill_(0.9);  // the oldest history frame: only in s_0's stack
  const torch::Tensor after = net->forward(observations, {}).first;
  EXPECT_FALSE(torch::equal(before[0][0], after[0][0]));
  EXPECT_TRUE(torch::equal(before.slice(1, 1), after.slice(1, 1)));
}

TEST(QNetworkTest, TheDepthOnlyFeedForwardVariantHasNoRgbOrLstmParts) {
  ModelConfig model = TinyModel();  // the DQN_CNN baseline (Fig. 8)
  model.use_rgb = false;
  model.use_vector = false;
  model.lstm_size = 0;
  model.dueling = false;
  QNetwork cnn(model);
  for (const auto& p : cnn->named_parameters()) {
    EXPECT_EQ(p.key().find("rgb"), std::string::npos);
    EXPECT_EQ(p.key().find("lstm"), std::string::npos);
  }
  NetworkInput depth_only;
  depth_only.depth = torch::rand({2, 4 + 3, model.height, model.width});
  EXPECT_EQ(cnn->forward(depth_only, {}).first.sizes(), (std::vector<int64_t>{2, 4, 6}));
}

TEST(QNetworkTest, PaperResolutionWorks) {
  ModelConfig model;  // Fig. 5 at 90×256
  model.height = 90;
  model.width = 256;
  QNetwork net(model);
  NetworkInput in;
  in.depth = torch::rand({1, 4, 90, 256});
  in.rgb = torch::rand({1, 4, 3, 90, 256});
  in.vector = torch::randn({1, 1, 10});
  EXPECT_EQ(net->forward(in, net->InitialState(1)).first.sizes(), (std::vector<int64_t>{1, 1, 6}));
}

TEST(WeightsBlobTest, Float32RoundTripIsBitExact) {
  torch::manual_seed(4);
  QNetwork a(TinyModel()), b(TinyModel());
  const WeightsBlob blob = ExportWeights(a);
  ASSERT_TRUE(ImportWeights(blob, b).ok());
  const auto pa = a->parameters(), pb = b->parameters();
  for (size_t i = 0; i < pa.size(); ++i) EXPECT_TRUE(torch::equal(pa[i], pb[i]));
  EXPECT_EQ(ExportWeights(b).bytes, blob.bytes);
}

TEST(WeightsBlobTest, Float16HalvesTheSizeWithinHalfPrecision) {
  QNetwork a(TinyModel()), b(TinyModel());
  const WeightsBlob blob = ExportWeights(a, BlobDtype::kFloat16);
  EXPECT_EQ(blob.bytes.size(), ExportWeights(a).bytes.size() / 2);
  ASSERT_TRUE(ImportWeights(blob, b).ok());
  const auto pa = a->parameters(), pb = b->parameters();
  for (size_t i = 0; i < pa.size(); ++i) EXPECT_TRUE(torch::allclose(pa[i], pb[i], 1e-3, 1e-4));
}

TEST(WeightsBlobTest, WrongArchitectureOrSizeIsRefusedAndLeavesTheNetwork) {
  QNetwork a(TinyModel());
  ModelConfig bigger = TinyModel();
  bigger.fc_size = 32;
  QNetwork b(bigger);
  const WeightsBlob before = ExportWeights(b);
  EXPECT_EQ(ImportWeights(ExportWeights(a), b).code(), StatusCode::kInvalidArgument);
  WeightsBlob truncated = ExportWeights(b);
  truncated.bytes.pop_back();
  EXPECT_EQ(ImportWeights(truncated, b).code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(ExportWeights(b).bytes, before.bytes);
}

TEST(ActingPolicyTest, GreedyPicksTheArgmaxAndEpsilonOneIsRandom) {
  ActingPolicy policy(TinyModel(), 1);
  torch::manual_seed(5);
  const NetworkInput observation = RandomInput(TinyModel(), 1, 1);
  auto state = policy.InitialState();
  const ActResult greedy = policy.Act(observation, state, 0.0);
  ASSERT_EQ(greedy.q_values.size(), 6u);
  EXPECT_TRUE(greedy.greedy);
  EXPECT_EQ(greedy.action, std::max_element(greedy.q_values.begin(), greedy.q_values.end()) - greedy.q_values.begin());
  EXPECT_FALSE(torch::equal(greedy.state.h, state.h)) << "the LSTM state advances";
  std::vector<int> counts(6, 0);
  for (int i = 0; i < 600; ++i) ++counts[policy.Act(observation, state, 1.0).action];
  for (int c : counts) EXPECT_GT(c, 60);
}

}  // namespace
}  // namespace trackgym::policy
