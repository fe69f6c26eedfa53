// Every reward preset against values computed by hand (Python, double
// precision) at chosen points.
#include "trackgym/sim/reward.h"

#include <gtest/gtest.h>

namespace trackgym::sim {
namespace {

constexpr double kTol = 1e-12;

RewardTerms Cascade(const char* kind, double d, double h, double z) {
  RewardConfig config;
  config.kind = kind;
  return MakeRewardFunction(config)->Compute({d, h, z});
}

TEST(RewardTest, CascadeStage1IsEquation1) {
  const RewardTerms t = Cascade("cascade", 20, 50, 3);  // −2 − 20^0.4 / 20
  EXPECT_EQ(t.stage, 1);
  EXPECT_NEAR(t.total(), -2.1657227008669993, kTol);
  EXPECT_EQ(t.heading_bonus, 0);
  EXPECT_EQ(t.altitude_bonus, 0);
  EXPECT_NEAR(Cascade("cascade", 10.5, 0, 0).total(), -2.24394191036723, kTol);
}

TEST(RewardTest, CascadeStage2AddsTheHeadingBonusOfTheAbsoluteAngle) {
  const RewardTerms t = Cascade("cascade", 8, -30, 5);  // 1 − 8^0.4 + 1/30^0.4
  EXPECT_EQ(t.stage, 2);
  EXPECT_NEAR(t.total(), -1.0408588319698677, kTol);
  EXPECT_EQ(t.altitude_bonus, 0);
  // A negative angle gets the bonus of its magnitude, not the maximum.
  EXPECT_NEAR(t.heading_bonus, Cascade("cascade", 8, 30, 5).heading_bonus, kTol);
  EXPECT_NEAR(Cascade("cascade", 8, -0.05, 0).total(), 1.21448972151551, kTol);  // max(|h|, 0.1)
  EXPECT_NEAR(Cascade("cascade", 10, 45, 0).total(), -1.293756634862501, kTol);  // d = 10 is stage 2
}

TEST(RewardTest, CascadeStage3AddsTheAltitudeBonus) {
  const RewardTerms t = Cascade("cascade", 4, 10, -0.5);  // 1 − 4^0.4 + 10^−0.4 + 0.5^−0.4
  EXPECT_EQ(t.stage, 3);
  EXPECT_NEAR(t.total(), 0.9765139547341435, kTol);
  EXPECT_NEAR(Cascade("cascade", 6, 0, 0).total(), 3.976100351939941, kTol);  // d = 6 is stage 3
}

TEST(RewardTest, CascadeReferenceDiffersOnlyInStage1) {
  EXPECT_NEAR(Cascade("cascade_reference", 20, 50, 3).total(), -5.314454017339987, kTol);  // −2 − 20^0.4
  EXPECT_NEAR(Cascade("cascade_reference", 4, 10, -0.5).total(), 0.9765139547341435, kTol);
}

TEST(RewardTest, NoCascadeIsLinearInDistance) {
  EXPECT_NEAR(Cascade("no_cascade", 20, 50, 3).total(), -3.0, kTol);
  EXPECT_NEAR(Cascade("no_cascade", 4, 0, 0).total(), -1.4, kTol);
}

}  // namespace
}  // namespace trackgym::sim
