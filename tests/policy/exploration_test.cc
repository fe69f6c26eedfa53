#include "trackgym/policy/exploration.h"
#include "trackgym/policy/epsilon_schedule.h"

#include <cmath>
#include <map>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

namespace trackgym::policy {
namespace {

constexpr int kGreedy = 4;
constexpr int kActions = 6;

// Runs of consecutive exploratory steps with one action. Two runs that
// follow each other with the same action would count as one; with
// `num_actions` large that does not happen.
std::vector<int> RunLengths(Exploration* exploration, int num_actions, double epsilon, int steps) {
  std::vector<int> lengths;
  int length = 0, action = -1;
  for (int t = 0; t < steps; ++t) {
    bool random = false;
    const int a = exploration->Choose(kGreedy, num_actions, epsilon, &random);
    if (random && length > 0 && a == action) {
      ++length;
      continue;
    }
    if (length > 0) lengths.push_back(length);
    length = random ? 1 : 0;
    action = a;
  }
  return lengths;
}

TEST(EpsilonScheduleTest, ApeXEpsilonsSpanBaseToBaseToThePowerOfOnePlusAlpha) {
  EpsilonScheduleOptions apex;  // base 0.4, alpha 7
  EXPECT_DOUBLE_EQ(EpsilonSchedule(apex, 0, 8).Value(0), 0.4);
  EXPECT_NEAR(EpsilonSchedule(apex, 7, 8).Value(0), std::pow(0.4, 8), 1e-12);
  EXPECT_NEAR(EpsilonSchedule(apex, 3, 8).Value(0), std::pow(0.4, 1 + 7.0 * 3 / 7), 1e-12);
  EXPECT_DOUBLE_EQ(EpsilonSchedule(apex, 0, 1).Value(0), 0.4);
}

TEST(EpsilonScheduleTest, LinearAnnealsThenHolds) {
  EpsilonScheduleOptions linear;
  linear.kind = "linear";
  linear.start = 1.0;
  linear.end = 0.1;
  linear.decay_steps = 100;
  const EpsilonSchedule e(linear, 2, 4);
  EXPECT_DOUBLE_EQ(e.Value(0), 1.0);
  EXPECT_NEAR(e.Value(50), 0.55, 1e-12);
  EXPECT_DOUBLE_EQ(e.Value(100), 0.1);
  EXPECT_DOUBLE_EQ(e.Value(1000), 0.1);
}

TEST(ExplorationTest, PlainEpsilonGreedyExploresAtRateEpsilonOneStepAtATime) {
  Exploration exploration({}, 7);
  int random_steps = 0;
  std::vector<int> counts(kActions, 0);
  const int steps = 60000;
  for (int t = 0; t < steps; ++t) {
    bool random = false;
    const int a = exploration.Choose(kGreedy, kActions, 0.25, &random);
    if (random) {
      ++random_steps;
      ++counts[a];
    } else {
      EXPECT_EQ(a, kGreedy);
    }
  }
  EXPECT_NEAR(random_steps / double(steps), 0.25, 0.01);
  for (int c : counts) EXPECT_NEAR(c / double(random_steps), 1.0 / kActions, 0.015);
}

TEST(ExplorationTest, ExtendedRunsFollowTheTruncatedZetaDistribution) {
  Exploration exploration({10, 2.0}, 11);
  const std::vector<int> lengths = RunLengths(&exploration, 1 << 20, 0.02, 400000);
  ASSERT_GT(lengths.size(), 5000u);
  double normaliser = 0;
  for (int n = 1; n <= 10; ++n) normaliser += std::pow(n, -2.0);
  std::map<int, int> histogram;
  for (int n : lengths) ++histogram[n];
  EXPECT_LE(histogram.rbegin()->first, 10) << "never longer than max_duration";
  for (int n : {1, 2, 3, 5, 10}) {
    const double expected = std::pow(n, -2.0) / normaliser;
    const double observed = histogram[n] / double(lengths.size());
    // 4 standard errors of a binomial proportion.
    EXPECT_NEAR(observed, expected, 4 * std::sqrt(expected * (1 - expected) / lengths.size())) << "n = " << n;
  }
}

TEST(ExplorationTest, ZeroEpsilonIsGreedyAndLeavesARunInProgressAloneAndResetEndsIt) {
  Exploration exploration({10, 0.5}, 3);  // μ = 0.5: most runs last more than one step
  const double tiny = 1e-12;              // explores only by continuing a run
  int continued = 0;
  for (int episode = 0; episode < 200; ++episode) {
    exploration.Reset();
    bool random = false;
    EXPECT_EQ(exploration.Choose(kGreedy, kActions, tiny, &random), kGreedy);
    EXPECT_FALSE(random) << "no run after Reset()";
    const int held = exploration.Choose(kGreedy, kActions, 1.0, &random);
    ASSERT_TRUE(random);
    EXPECT_EQ(exploration.Choose(kGreedy, kActions, 0.0, &random), kGreedy);
    EXPECT_FALSE(random);
    const int next = exploration.Choose(kGreedy, kActions, tiny, &random);
    if (random) {
      EXPECT_EQ(next, held) << "the run goes on after the greedy step";
      ++continued;
    }
  }
  // P(n > 1) = 1 − 1/Σ n^−0.5 ≈ 0.80.
  EXPECT_NEAR(continued / 200.0, 0.80, 0.1);
}

TEST(ExplorationTest, BadOptionsThrow) {
  EXPECT_THROW(Exploration({0, 2.0}, 1), std::invalid_argument);
  EXPECT_THROW(Exploration({5, 0.0}, 1), std::invalid_argument);
}

}  // namespace
}  // namespace trackgym::policy
