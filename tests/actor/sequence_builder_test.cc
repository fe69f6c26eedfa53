// SequenceBuilder: which sequences an episode becomes, what each carries,
// and its initial priority against the formula.
#include <gtest/gtest.h>

#include "trackgym/actor/sequence_builder.h"
#include "trackgym/common/frame_codec.h"
#include "trackgym/common/message_validation.h"

namespace trackgym::actor {
namespace {

constexpr int kH = 2, kW = 3;

// Observation number `index`: every depth pixel and vector entry holds it.
EncodedObservation Obs(int index) {
  EncodedObservation o;
  o.height = kH;
  o.width = kW;
  o.depth.assign(kH * kW, static_cast<uint16_t>(index));
  o.rgb.assign(kH * kW * 3, static_cast<uint8_t>(index));
  o.vector.assign(10, static_cast<float>(index));
  o.depth_frame = EncodeFrame(o.depth.data(), {kH, kW, 1, FrameDtype::kUint16}, FrameCodec::kZstd);
  o.rgb_frame = EncodeFrame(o.rgb.data(), {kH, kW, 3, FrameDtype::kUint8}, FrameCodec::kRaw);
  return o;
}

FlatState State(int index) { return {{static_cast<float>(index), 0.5f}, {-static_cast<float>(index), 1.5f}}; }

int FrameValue(const msg::Frame& f) {
  std::vector<uint8_t> pixels;
  EXPECT_TRUE(DecodeFrame(f, &pixels).ok());
  return reinterpret_cast<const uint16_t*>(pixels.data())[0];
}

SequenceBuilderConfig Config() {
  SequenceBuilderConfig c;
  c.actor_id = 3;
  c.length = 8;
  c.period = 4;
  c.history_frames = 3;
  c.burn_in = 2;
  c.gamma = 0.9;
  c.priority_eta = 0.9;
  return c;
}

// Runs an episode of `steps` steps ending with `end`; Q-values of
// observation t are {t, 2t, ...}, action t % 6, reward t / 10.
std::vector<msg::Sequence> RunEpisode(SequenceBuilder& b, int steps, StepEnd end) {
  std::vector<msg::Sequence> out;
  b.Begin(42, Obs(0), State(0));
  auto q = [](int t) {
    std::vector<float> v(6);
    for (int a = 0; a < 6; ++a) v[a] = static_cast<float>(t * (a + 1)) / 10;
    return v;
  };
  for (int t = 0; t < steps; ++t) {
    for (auto& s : b.Act(q(t), t % 6, 7)) out.push_back(std::move(s));
    const StepEnd e = t + 1 == steps ? end : StepEnd::kNone;
    for (auto& s : b.Step(static_cast<float>(t) / 10, e, Obs(t + 1), State(t + 1),
                          e == StepEnd::kTruncated ? q(t + 1) : std::vector<float>{})) {
      out.push_back(std::move(s));
    }
  }
  return out;
}

TEST(SequenceBuilderTest, OverlappingWindowsAndOneEndingAtTheEpisodeEnd) {
  SequenceBuilder b(Config());
  const auto seqs = RunEpisode(b, 22, StepEnd::kTerminated);
  // Regular windows at 0, 4, 8, 12 (emitted once o_{start+8} is acted on),
  // then the last 8 steps [14, 22).
  std::vector<uint32_t> starts;
  for (const auto& s : seqs) starts.push_back(s.first_step());
  EXPECT_EQ(starts, (std::vector<uint32_t>{0, 4, 8, 12, 14}));
  for (const auto& s : seqs) {
    EXPECT_EQ(s.num_steps(), 8u);
    EXPECT_TRUE(ValidateSequence(s).ok());
    EXPECT_EQ(s.actor_id(), 3u);
    EXPECT_EQ(s.episode_id(), 42u);
    EXPECT_EQ(s.weights_version(), 7u);
  }
  const msg::Sequence& last = seqs.back();
  EXPECT_EQ(last.step_end().back(), static_cast<uint8_t>(StepEnd::kTerminated));
  EXPECT_EQ(last.discounts().back(), 0.0f);
  EXPECT_EQ(last.discounts().front(), 1.0f);
}

TEST(SequenceBuilderTest, SequenceCarriesItsFramesHistoryStateAndSteps) {
  SequenceBuilder b(Config());
  const auto seqs = RunEpisode(b, 22, StepEnd::kTerminated);
  const msg::Sequence& s = seqs[1];  // starts at step 4
  ASSERT_EQ(s.depth_frames().size(), 3u + 8u + 1u);
  for (size_t i = 0; i < s.depth_frames().size(); ++i) EXPECT_EQ(FrameValue(s.depth_frames()[i]), 1 + static_cast<int>(i));
  ASSERT_EQ(s.rgb_frames().size(), 12u);
  EXPECT_EQ(s.lstm_h(), (std::vector<float>{4, 0.5f}));
  EXPECT_EQ(s.lstm_c(), (std::vector<float>{-4, 1.5f}));
  ASSERT_EQ(s.vector_obs().size(), 9u * 10u);
  EXPECT_EQ(s.vector_obs().front(), 4.0f);
  EXPECT_EQ(s.vector_obs().back(), 12.0f);
  for (int j = 0; j < 8; ++j) {
    EXPECT_EQ(s.actions()[j], (4 + j) % 6);
    EXPECT_FLOAT_EQ(s.rewards()[j], static_cast<float>(4 + j) / 10);
  }
  // At the episode start the history repeats the first frame.
  const msg::Sequence& first = seqs[0];
  for (int i = 0; i < 4; ++i) EXPECT_EQ(FrameValue(first.depth_frames()[i]), 0);
  EXPECT_EQ(FrameValue(first.depth_frames()[4]), 1);
}

TEST(SequenceBuilderTest, ShortEpisodeBecomesOneShortSequence) {
  SequenceBuilder b(Config());
  const auto seqs = RunEpisode(b, 5, StepEnd::kTruncated);
  ASSERT_EQ(seqs.size(), 1u);
  EXPECT_EQ(seqs[0].first_step(), 0u);
  EXPECT_EQ(seqs[0].num_steps(), 5u);
  EXPECT_EQ(seqs[0].depth_frames().size(), 3u + 5u + 1u);
  EXPECT_EQ(seqs[0].step_end().back(), static_cast<uint8_t>(StepEnd::kTruncated));
  EXPECT_EQ(seqs[0].discounts().back(), 1.0f);  // a truncation bootstraps
  EXPECT_TRUE(ValidateSequence(seqs[0]).ok());
}

// η max + (1 − η) mean of the one-step TD errors of steps [from, to) of RunEpisode.
double ExpectedPriority(int from, int to) {
  std::vector<double> td;
  for (int t = from; t < to; ++t) {
    const double max_next = (t + 1) * 6 / 10.0;
    const double taken = t * (t % 6 + 1) / 10.0;
    td.push_back(std::abs(t / 10.0 + 0.9 * max_next - taken));
  }
  const double max_td = *std::max_element(td.begin(), td.end());
  double sum = 0;
  for (double d : td) sum += d;
  return 0.9 * max_td + 0.1 * sum / static_cast<double>(td.size());
}

TEST(SequenceBuilderTest, InitialPriorityIsEtaMaxPlusMeanOfOneStepTdErrorsOfTheLearnedSteps) {
  SequenceBuilder b(Config());
  // Q(o_t, a) = t(a+1)/10, a_t = t % 6, r_t = t/10, γ = 0.9, length 8, period 4, burn-in 2.
  const auto seqs = RunEpisode(b, 12, StepEnd::kTruncated);
  ASSERT_EQ(seqs.size(), 2u);
  ASSERT_EQ(seqs[0].first_step(), 0u);
  ASSERT_EQ(seqs[1].first_step(), 4u);
  // The episode's first sequence starts from the true zero state: all its steps are learned.
  EXPECT_NEAR(seqs[0].initial_priority(), ExpectedPriority(0, 8), 1e-5);
  // A later one burns in steps 4 and 5 first.
  EXPECT_NEAR(seqs[1].initial_priority(), ExpectedPriority(6, 12), 1e-5);
}

TEST(SequenceBuilderTest, TerminalStepDoesNotBootstrap) {
  SequenceBuilderConfig c = Config();
  c.burn_in = 0;
  c.priority_eta = 1.0;
  SequenceBuilder b(c);
  b.Begin(1, Obs(0), State(0));
  ASSERT_TRUE(b.Act({0, 0, 0, 0, 2.0f, 0}, 4, 1).empty());
  const auto seqs = b.Step(10.0f, StepEnd::kTerminated, Obs(1), State(1));
  ASSERT_EQ(seqs.size(), 1u);
  EXPECT_NEAR(seqs[0].initial_priority(), 8.0, 1e-6);  // |10 − 2|, no γ·max Q(o_1)
}

TEST(SequenceBuilderTest, PrioritiesMeasureTheRewardInTheLearnersUnits) {
  SequenceBuilderConfig c = Config();
  c.burn_in = 0;
  c.priority_eta = 1.0;
  c.reward_scale = 0.01;  // the learner's Q-values are in hundredths of the reward
  SequenceBuilder b(c);
  b.Begin(1, Obs(0), State(0));
  ASSERT_TRUE(b.Act({0, 0, 0, 0, 0.25f, 0}, 4, 1).empty());
  const auto seqs = b.Step(100.0f, StepEnd::kTerminated, Obs(1), State(1));
  ASSERT_EQ(seqs.size(), 1u);
  EXPECT_NEAR(seqs[0].initial_priority(), 0.75, 1e-6);  // |0.01 · 100 − 0.25|
  EXPECT_EQ(seqs[0].rewards()[0], 100.0f) << "the sequence keeps the environment's reward";
}

// With value rescaling the actor's Q-values are h(return), h(x) = sign(x)(√(|x|+1) − 1)
// here (ε = 0): the TD error is taken as the learner takes it, between h-values,
// not between a raw reward and an h-value.
TEST(SequenceBuilderTest, PrioritiesWithValueRescalingCompareRescaledTargets) {
  SequenceBuilderConfig c = Config();
  c.burn_in = 0;
  c.priority_eta = 1.0;
  c.gamma = 1.0;
  c.value_rescaling = true;
  c.rescaling_epsilon = 0.0;
  SequenceBuilder b(c);
  b.Begin(1, Obs(0), State(0));
  ASSERT_TRUE(b.Act({0, 0.5f, 0, 0, 0, 0}, 1, 1).empty());
  ASSERT_TRUE(b.Step(5.0f, StepEnd::kNone, Obs(1), State(1)).empty());
  ASSERT_TRUE(b.Act({0, 1.0f, 0, 0, 0, 0}, 1, 1).empty());  // h(3) = 1
  const auto seqs = b.Step(3.0f, StepEnd::kTerminated, Obs(2), State(2));
  ASSERT_EQ(seqs.size(), 1u);
  // Step 0: h(5 + h⁻¹(1)) − 0.5 = h(8) − 0.5 = 1.5 (not 5 + 1 − 0.5); step 1: h(3) − 1 = 0.
  EXPECT_NEAR(seqs[0].initial_priority(), 1.5, 1e-6);
}

// Misuse is a bug in the caller, caught in the release build too (the
// default build defines NDEBUG, which used to compile these checks out).
TEST(SequenceBuilderDeathTest, ActingTwiceWithoutAStepOrAnActionOutsideTheQValuesAborts) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  SequenceBuilder b(Config());
  b.Begin(1, Obs(0), State(0));
  const std::vector<float> q(6, 0.0f);
  EXPECT_DEATH(b.Act(q, 6, 1), "check failed: .*an action outside the Q-values");
  (void)b.Act(q, 1, 1);
  EXPECT_DEATH(b.Act(q, 1, 1), "check failed: .*Act\\(\\) twice without Step\\(\\)");
}

}  // namespace
}  // namespace trackgym::actor
