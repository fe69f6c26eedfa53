// The baselines a learned policy is judged against, and the tally both are
// reported in (Table I's columns).
#include "trackgym/sim/baseline_policy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

#include "log_guard.h"
#include "trackgym/sim/episode_tally.h"
#include "trackgym/sim/scripted_pursuit.h"

namespace trackgym::sim {
namespace {

using testing::TrackGymTest;

class BaselineTest : public TrackGymTest {};

StepInfo Ending(Termination how, int step, double episode_return) {
  StepInfo info;
  info.termination = how;
  info.step = step;
  info.episode_return = episode_return;
  return info;
}

TEST_F(BaselineTest, ATallyCountsSuccessStepsOverSuccessesOnlyAndEveryEnding) {
  EpisodeTally tally;
  EXPECT_TRUE(std::isnan(tally.mean_interception_steps())) << "no success yet";
  EXPECT_EQ(tally.success_rate(), 0.0);
  tally.Add(Ending(Termination::kIntercepted, 10, 100));
  tally.Add(Ending(Termination::kIntercepted, 20, 90));
  tally.Add(Ending(Termination::kTimeLimit, 100, -5));
  tally.Add(Ending(Termination::kCollision, 7, -105));
  EXPECT_EQ(tally.episodes, 4);
  EXPECT_EQ(tally.successes(), 2);
  EXPECT_DOUBLE_EQ(tally.success_rate(), 0.5);
  EXPECT_DOUBLE_EQ(tally.mean_interception_steps(), 15.0) << "the failures' 107 steps do not count";
  EXPECT_DOUBLE_EQ(tally.mean_return(), 20.0);
  EXPECT_EQ(tally.ended(Termination::kTimeLimit), 1);
  EXPECT_EQ(tally.ended(Termination::kCollision), 1);
  EXPECT_EQ(tally.ended(Termination::kGeofence), 0);
}

TEST_F(BaselineTest, PoliciesAreNamedAsTheCommandLineNamesThem) {
  EXPECT_EQ(ParseBaselineKind("scripted"), BaselineKind::kScripted);
  EXPECT_EQ(ParseBaselineKind("random"), BaselineKind::kRandom);
  EXPECT_EQ(ParseBaselineKind("forward"), BaselineKind::kForward);
  EXPECT_FALSE(ParseBaselineKind("greedy").has_value());
}

TEST_F(BaselineTest, ForwardFliesForwardScriptedPursuesAndRandomIsSeededAndCoversEveryAction) {
  EnvConfig config;
  DroneEnv env(config);
  env.Reset(5);
  BaselinePolicy forward(BaselineKind::kForward, 1), scripted(BaselineKind::kScripted, 1);
  EXPECT_EQ(forward.Choose(env), static_cast<int>(Action::kForward));
  EXPECT_EQ(scripted.Choose(env), ScriptedPursuitAction(env));
  BaselinePolicy a(BaselineKind::kRandom, 7), b(BaselineKind::kRandom, 7), c(BaselineKind::kRandom, 8);
  std::vector<int> from_a, from_b, from_c;
  for (int i = 0; i < 200; ++i) {
    from_a.push_back(a.Choose(env));
    from_b.push_back(b.Choose(env));
    from_c.push_back(c.Choose(env));
  }
  EXPECT_EQ(from_a, from_b) << "the same seed, the same actions";
  EXPECT_NE(from_a, from_c);
  const std::set<int> seen(from_a.begin(), from_a.end());
  EXPECT_EQ(seen.size(), static_cast<size_t>(kNumActions));
  EXPECT_GE(*seen.begin(), 0);
  EXPECT_LT(*seen.rbegin(), kNumActions);
}

}  // namespace
}  // namespace trackgym::sim
