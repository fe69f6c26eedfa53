// That an actor's network input equals the learner's for the same frames
// (what the actor acted on is what is learned), and the actor's parts.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "trackgym/actor/actor_config.h"
#include "trackgym/actor/episode_level.h"
#include "trackgym/actor/episode_target.h"
#include "trackgym/actor/frame_history.h"
#include "trackgym/actor/observation_encoder.h"
#include "trackgym/actor/run_seeds.h"
#include "trackgym/actor/sequence_builder.h"
#include "trackgym/actor/weights_follower.h"
#include "trackgym/common/message_validation.h"
#include "trackgym/policy/epsilon_schedule.h"
#include "trackgym/learner/batch_builder.h"

namespace trackgym::actor {
namespace {

TEST(ActorConfigTest, ExplorationKeysReachTheSchedules) {
  ActorConfig c;
  c.epsilon_schedule = "linear";
  c.epsilon_start = 0.9;
  c.epsilon_end = 0.2;
  c.epsilon_decay_steps = 10;
  EXPECT_DOUBLE_EQ(policy::EpsilonSchedule(c.epsilon_options(), 0, 2).Value(5), 0.55);
  c.epsilon_schedule = "apex";
  c.apex_base = 0.5;
  c.apex_alpha = 1;
  EXPECT_DOUBLE_EQ(policy::EpsilonSchedule(c.epsilon_options(), 1, 2).Value(0), 0.25);
  c.exploration_max_duration = 7;
  c.exploration_duration_exponent = 3;
  EXPECT_EQ(c.exploration_options().max_duration, 7);
  EXPECT_DOUBLE_EQ(c.exploration_options().duration_exponent, 3);
}

TEST(EpisodeLevelTest, WithoutAShareOrAboveLevelZeroEveryEpisodeIsAtTheCurrentLevel) {
  for (uint64_t e = 0; e < 200; ++e) {
    const uint64_t seed = EpisodeSeed(1, 0, e);
    EXPECT_EQ(EpisodeLevel(3, 0.0, seed), 3);
    EXPECT_EQ(EpisodeLevel(0, 0.5, seed), 0);
    EXPECT_EQ(EpisodeLevel(0, 1.0, seed), 0);
  }
}

// A share p of episodes at a lower level, each lower level equally often;
// the same seed gives the same level.
TEST(EpisodeLevelTest, TheShareOfEpisodesRehearsesTheLowerLevelsUniformly) {
  constexpr int kEpisodes = 40000;
  std::array<int, 4> count{};
  for (uint64_t e = 0; e < kEpisodes; ++e) {
    const uint64_t seed = EpisodeSeed(7, 1, e);
    const int level = EpisodeLevel(3, 0.4, seed);
    ASSERT_GE(level, 0);
    ASSERT_LE(level, 3);
    ASSERT_EQ(level, EpisodeLevel(3, 0.4, seed));
    ++count[level];
  }
  // Binomial standard deviations: 0.0024 for the current level's share, 0.0017 for each lower one's.
  EXPECT_NEAR(count[3] / double(kEpisodes), 0.6, 0.012);
  for (int level = 0; level < 3; ++level) EXPECT_NEAR(count[level] / double(kEpisodes), 0.4 / 3, 0.009) << level;
  for (uint64_t e = 0; e < 200; ++e) EXPECT_LT(EpisodeLevel(2, 1.0, EpisodeSeed(7, 1, e)), 2);
}

// A share p of episodes with a hovering target, drawn apart from the level's draw; the same seed gives the
// same answer.
TEST(EpisodeTargetTest, TheShareOfEpisodesHasAHoveringTargetIndependentlyOfTheirLevel) {
  constexpr int kEpisodes = 40000;
  int hovering = 0, lower = 0, hovering_at_lower = 0;
  for (uint64_t e = 0; e < kEpisodes; ++e) {
    const uint64_t seed = EpisodeSeed(7, 1, e);
    const bool hovers = EpisodeTargetHovers(0.25, seed);
    ASSERT_EQ(hovers, EpisodeTargetHovers(0.25, seed));
    const bool at_lower = EpisodeLevel(3, 0.5, seed) < 3;
    hovering += hovers;
    lower += at_lower;
    hovering_at_lower += hovers && at_lower;
  }
  // Binomial standard deviations: 0.0022 for the share over all episodes, 0.0031 over the lower levels'.
  EXPECT_NEAR(hovering / double(kEpisodes), 0.25, 0.01);
  EXPECT_NEAR(hovering_at_lower / double(lower), 0.25, 0.013) << "independent of the level's draw";
  for (uint64_t e = 0; e < 200; ++e) {
    EXPECT_FALSE(EpisodeTargetHovers(0.0, EpisodeSeed(7, 1, e)));
    EXPECT_TRUE(EpisodeTargetHovers(1.0, EpisodeSeed(7, 1, e)));
  }
}

TEST(ActorConfigTest, AHoveringTargetShareOutsideZeroToOneIsRefusedByName) {
  ActorConfig c;
  c.hovering_target_share = -0.1;
  try {
    c.Validate();
    FAIL() << "accepted hovering_target_share -0.1";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("hovering_target_share"), std::string::npos) << e.what();
  }
}

TEST(ActorConfigTest, ALowerLevelShareOutsideZeroToOneIsRefusedByName) {
  ActorConfig c;
  c.lower_level_share = 1.5;
  try {
    c.Validate();
    FAIL() << "accepted lower_level_share 1.5";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("lower_level_share"), std::string::npos) << e.what();
  }
}

policy::ModelConfig SmallModel() {
  policy::ModelConfig m;
  m.height = 6;
  m.width = 8;
  m.conv_channels = {2};
  m.conv_kernels = {3};
  m.conv_strides = {1};
  m.fc_size = 4;
  m.lstm_size = 3;
  return m;
}

sim::Observation RandomObservation(int height, int width, uint32_t seed) {
  sim::Observation o;
  o.camera.height = height;
  o.camera.width = width;
  uint32_t x = seed * 2654435761u + 1;
  auto next = [&] { return x = x * 1664525u + 1013904223u; };
  for (int i = 0; i < height * width; ++i) o.camera.depth.push_back(static_cast<float>(next() % 12000) / 100.0f);
  for (int i = 0; i < height * width * 3; ++i) o.camera.rgb.push_back(static_cast<uint8_t>(next() >> 24));
  for (int i = 0; i < sim::kFlightReadings; ++i) o.vector.push_back(static_cast<float>(next() % 1000) / 10.0f);
  return o;
}

TEST(WeightsFollowerTest, WithinOneLearnerOnlyAHigherVersionIsNewer) {
  WeightsFollower follower;
  EXPECT_TRUE(follower.IsNewer(7, 1));
  EXPECT_FALSE(follower.Applied(7, 5));
  EXPECT_FALSE(follower.IsNewer(7, 5));
  EXPECT_FALSE(follower.IsNewer(7, 4));
  EXPECT_TRUE(follower.IsNewer(7, 6));
  EXPECT_TRUE(follower.Applied(7, 9)) << "versions 6 to 8 were skipped";
  EXPECT_EQ(follower.version(), 9u);
}

// The restarted learner resumes from its checkpoint at a lower update count.
TEST(WeightsFollowerTest, ARestartedLearnersLowerVersionsAreTakenUp) {
  WeightsFollower follower;
  EXPECT_FALSE(follower.IsAnotherLearner(7)) << "no learner before the first weights";
  follower.Applied(7, 900);
  EXPECT_FALSE(follower.IsAnotherLearner(7));
  EXPECT_TRUE(follower.IsAnotherLearner(8));
  EXPECT_TRUE(follower.IsNewer(8, 601));
  EXPECT_FALSE(follower.Applied(8, 601)) << "a new learner skips nothing of its own";
  EXPECT_FALSE(follower.IsNewer(8, 600));
  EXPECT_TRUE(follower.IsNewer(8, 602));
}

TEST(ObservationEncoderTest, DepthIsQuantizedOverMaxDepthAndClipped) {
  sim::Observation o = RandomObservation(1, 3, 1);
  o.camera.depth = {0.0f, 50.0f, 250.0f};
  const EncodedObservation e = ObservationEncoder(100.0, true, 1).Encode(o);
  EXPECT_EQ(e.depth, (std::vector<uint16_t>{0, 32768, 65535}));
  EXPECT_TRUE(ValidateFrame(e.depth_frame, {}).ok());
  EXPECT_EQ(e.rgb, o.camera.rgb);
}

TEST(ObservationEncoderTest, QuantizeGivesWhatEncodeGivesWithoutTheWireFrames) {
  const sim::Observation o = RandomObservation(6, 8, 3);
  const ObservationEncoder encoder(100.0, true, 1);
  const EncodedObservation encoded = encoder.Encode(o), quantized = encoder.Quantize(o);
  EXPECT_EQ(quantized.depth, encoded.depth);
  EXPECT_EQ(quantized.rgb, encoded.rgb);
  EXPECT_EQ(quantized.vector, encoded.vector);
  EXPECT_EQ(quantized.height, 6);
  EXPECT_EQ(quantized.width, 8);
  EXPECT_TRUE(quantized.depth_frame.data().empty());
  EXPECT_TRUE(quantized.rgb_frame.data().empty());
  EXPECT_FALSE(encoded.depth_frame.data().empty());
}

TEST(ActorLearnerParityTest, ActorInputEqualsLearnerInputForTheSameSteps) {
  const policy::ModelConfig model = SmallModel();
  const ObservationEncoder encoder(100.0, true, 1);
  SequenceBuilderConfig bc;
  bc.length = 4;
  bc.period = 4;
  bc.history_frames = model.frame_stack - 1;
  SequenceBuilder builder(bc);
  FrameHistory history(model);
  std::vector<policy::NetworkInput> acted;
  EncodedObservation first = encoder.Encode(RandomObservation(6, 8, 0));
  history.Reset(first);
  builder.Begin(9, first, FlatState{std::vector<float>(3, 0.f), std::vector<float>(3, 0.f)});
  std::vector<msg::Sequence> seqs;
  for (int t = 0; t < 3; ++t) {
    acted.push_back(history.Input());
    builder.Act(std::vector<float>(6, 0.f), 1, 1);
    EncodedObservation next = encoder.Encode(RandomObservation(6, 8, static_cast<uint32_t>(t + 1)));
    history.Push(next);
    auto out = builder.Step(1.0f, t == 2 ? StepEnd::kTerminated : StepEnd::kNone, next,
                            FlatState{std::vector<float>(3, 0.f), std::vector<float>(3, 0.f)});
    for (auto& s : out) seqs.push_back(std::move(s));
  }
  acted.push_back(history.Input());
  ASSERT_EQ(seqs.size(), 1u);
  msg::SampleBatch batch;
  batch.sequences(seqs);
  batch.importance_weights({1.0});
  learner::TrainingBatch tb;
  ASSERT_TRUE(learner::BuildTrainingBatch(batch, model, 4, &tb).ok());
  const int64_t k = model.frame_stack;
  for (int64_t t = 0; t < 4; ++t) {
    // Observation t of the batch stacks frames t .. t + K − 1.
    EXPECT_TRUE(torch::equal(tb.observations.depth[0].narrow(0, t, k), acted[t].depth[0])) << t;
    EXPECT_TRUE(torch::equal(tb.observations.rgb[0].narrow(0, t, k), acted[t].rgb[0])) << t;
    EXPECT_TRUE(torch::equal(tb.observations.vector[0][t], acted[t].vector[0][0])) << t;
  }
  // Three real steps, one padded: mask 0, discount 0, end 1 there.
  EXPECT_TRUE(torch::equal(tb.mask[0], torch::tensor({1.f, 1.f, 1.f, 0.f})));
  EXPECT_TRUE(torch::equal(tb.discounts[0], torch::tensor({1.f, 1.f, 0.f, 0.f})));
  EXPECT_TRUE(torch::equal(tb.ends[0], torch::tensor({0.f, 0.f, 1.f, 1.f})));
  EXPECT_EQ(tb.initial_state.h.sizes(), (torch::IntArrayRef{1, 3}));
}

TEST(BatchBuilderTest, SequencesThatDoNotFitTheModelAreRefusedWithTheReason) {
  const policy::ModelConfig model = SmallModel();
  const ObservationEncoder encoder(100.0, true, 1);
  SequenceBuilderConfig bc;
  bc.length = 2;
  bc.period = 2;
  bc.history_frames = 1;  // the model stacks 4 frames: needs 3
  SequenceBuilder builder(bc);
  builder.Begin(1, encoder.Encode(RandomObservation(6, 8, 0)), {});
  builder.Act(std::vector<float>(6, 0.f), 0, 1);
  auto seqs = builder.Step(0.f, StepEnd::kTerminated, encoder.Encode(RandomObservation(6, 8, 1)), {});
  msg::SampleBatch batch;
  batch.sequences(seqs);
  batch.importance_weights({1.0});
  learner::TrainingBatch tb;
  Status s = learner::BuildTrainingBatch(batch, model, 2, &tb);
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("history frames"), std::string::npos) << s.message();
  policy::ModelConfig wider = model;
  wider.width = 10;
  bc.history_frames = 3;
  SequenceBuilder b2(bc);
  b2.Begin(1, encoder.Encode(RandomObservation(6, 8, 0)), {});
  b2.Act(std::vector<float>(6, 0.f), 0, 1);
  b2.Step(0.f, StepEnd::kNone, encoder.Encode(RandomObservation(6, 8, 1)), {});
  b2.Act(std::vector<float>(6, 0.f), 0, 1);
  batch.sequences(b2.Step(0.f, StepEnd::kTerminated, encoder.Encode(RandomObservation(6, 8, 2)), {}));
  ASSERT_EQ(batch.sequences().size(), 1u);
  ASSERT_EQ(batch.sequences()[0].num_steps(), 2u);
  s = learner::BuildTrainingBatch(batch, wider, 2, &tb);
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("does not fit"), std::string::npos) << s.message();
  s = learner::BuildTrainingBatch(batch, model, 1, &tb);
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);  // more steps than the configured length
  EXPECT_NE(s.message().find("more than the configured"), std::string::npos) << s.message();
  EXPECT_TRUE(learner::BuildTrainingBatch(batch, model, 2, &tb).ok());
}

}  // namespace
}  // namespace trackgym::actor
