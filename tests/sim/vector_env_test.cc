// VectorEnv: n envs on their own threads equal n single DroneEnvs with the
// seeds it promises, across auto-resets.
#include "trackgym/sim/vector_env.h"

#include <gtest/gtest.h>

#include <cstring>
#include <stdexcept>
#include <vector>

#include "log_guard.h"

namespace trackgym::sim {
namespace {

class VectorEnvTest : public testing::TrackGymTest {
 protected:
  // A short episode (12 steps) on a small camera, so that auto-resets come
  // soon; with the optional range rate, whose reading restarts at each reset.
  static EnvConfig ShortEpisodes() {
    EnvConfig c;
    c.camera.width = 32;
    c.camera.height = 12;
    c.max_steps = 12;
    c.observation.range_rate = true;
    return c;
  }
};

// The batch buffers of n envs.
struct Buffers {
  Buffers(int n, const EnvConfig& c)
      : pixels(static_cast<size_t>(c.camera.width * c.camera.height)),
        readings(static_cast<size_t>(VectorObservationSize(c))),
        depth(n * pixels), rgb(n * pixels * 3), vector(n * readings), reward(n),
        terminated(new bool[n]), truncated(new bool[n]), step(n) {}
  VectorEnv::Batch batch() {
    VectorEnv::Batch b;
    b.depth = depth.data();
    b.rgb = rgb.data();
    b.vector = vector.data();
    b.reward = reward.data();
    b.terminated = terminated.get();
    b.truncated = truncated.get();
    b.step = step.data();
    return b;
  }
  bool RowIs(int i, const Observation& o) const {
    return std::memcmp(depth.data() + i * pixels, o.camera.depth.data(), pixels * sizeof(float)) == 0 &&
           std::memcmp(rgb.data() + i * pixels * 3, o.camera.rgb.data(), pixels * 3) == 0 &&
           o.vector.size() == readings &&
           std::memcmp(vector.data() + i * readings, o.vector.data(), readings * sizeof(float)) == 0;
  }
  size_t pixels;
  size_t readings;
  std::vector<float> depth;
  std::vector<uint8_t> rgb;
  std::vector<float> vector;
  std::vector<double> reward;
  std::unique_ptr<bool[]> terminated, truncated;
  std::vector<int32_t> step;
};

TEST_F(VectorEnvTest, EqualsSingleEnvsWithItsSeedsAcrossAutoResets) {
  const EnvConfig config = ShortEpisodes();
  constexpr int kEnvs = 3;
  constexpr uint64_t kSeed = 40;
  VectorEnv envs(config, kEnvs);
  Buffers out(kEnvs, config);
  envs.Reset(kSeed, out.batch());

  std::vector<std::unique_ptr<DroneEnv>> single;
  std::vector<int> episodes(kEnvs, 0);
  std::vector<bool> ended(kEnvs, false);
  for (int i = 0; i < kEnvs; ++i) {
    single.push_back(std::make_unique<DroneEnv>(config));
    ASSERT_TRUE(out.RowIs(i, single[i]->Reset(kSeed + i))) << "env " << i << " starts with seed " << kSeed + i;
  }
  int auto_resets = 0;
  for (int t = 0; t < 30; ++t) {
    std::vector<int> actions(kEnvs);
    for (int i = 0; i < kEnvs; ++i) actions[i] = (t + 2 * i) % kNumActions;
    envs.Step(actions.data(), out.batch());
    for (int i = 0; i < kEnvs; ++i) {
      if (ended[i]) {
        // The step after an episode's end is the next episode's first observation.
        ++episodes[i];
        const Observation first = single[i]->Reset(kSeed + i + episodes[i] * kEnvs);
        ASSERT_TRUE(out.RowIs(i, first)) << "env " << i << " step " << t;
        EXPECT_EQ(out.reward[i], 0);
        EXPECT_FALSE(out.terminated[i] || out.truncated[i]);
        EXPECT_EQ(out.step[i], 0);
        ended[i] = false;
        ++auto_resets;
        continue;
      }
      const StepResult r = single[i]->Step(actions[i]);
      ASSERT_TRUE(out.RowIs(i, r.observation)) << "env " << i << " step " << t;
      EXPECT_EQ(out.reward[i], r.reward);
      EXPECT_EQ(out.terminated[i], r.terminated);
      EXPECT_EQ(out.truncated[i], r.truncated);
      EXPECT_EQ(out.step[i], r.info.step);
      ended[i] = r.terminated || r.truncated;
    }
  }
  EXPECT_GE(auto_resets, kEnvs) << "every env ended an episode within 30 steps of 12-step episodes";
}

TEST_F(VectorEnvTest, AnActionOutsideTheRangeIsRefusedBeforeAnyEnvSteps) {
  const EnvConfig config = ShortEpisodes();
  VectorEnv envs(config, 2);
  Buffers out(2, config);
  envs.Reset(1, out.batch());
  const std::vector<int> bad{0, kNumActions};
  try {
    envs.Step(bad.data(), out.batch());
    ADD_FAILURE() << "accepted action " << kNumActions;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("env 1"), std::string::npos) << e.what();
  }
  const std::vector<int> good{4, 4};
  envs.Step(good.data(), out.batch());
  EXPECT_EQ(out.step[0], 1) << "the refused call stepped nothing";
  EXPECT_EQ(out.step[1], 1);
}

}  // namespace
}  // namespace trackgym::sim
