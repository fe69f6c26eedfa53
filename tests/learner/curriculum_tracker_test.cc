// CurriculumTracker: the level rises after `window` episodes at the current
// level reach the threshold, never past max_level, ignoring other levels.
#include <gtest/gtest.h>

#include "trackgym/learner/curriculum_tracker.h"

namespace trackgym::learner {
namespace {

CurriculumSchedule Schedule(double threshold, int window) {
  CurriculumSchedule s;
  s.success_threshold = threshold;
  s.window = window;
  return s;
}

TEST(CurriculumTrackerTest, RisesOnceTheWindowReachesTheThreshold) {
  CurriculumTracker t(Schedule(0.75, 4), 0, 6);
  EXPECT_FALSE(t.Observe(true, 0));
  EXPECT_FALSE(t.Observe(true, 0));
  EXPECT_FALSE(t.Observe(false, 0));
  EXPECT_EQ(t.level(), 0);                 // 3 episodes: window not full
  EXPECT_TRUE(t.Observe(true, 0));         // 3/4 = 0.75
  EXPECT_EQ(t.level(), 1);
  EXPECT_DOUBLE_EQ(t.success_rate(), 0);   // a new level starts a new window
  EXPECT_EQ(t.episodes(), 4u);
}

TEST(CurriculumTrackerTest, StaysBelowTheThresholdAndCountsOnlyTheLastWindow) {
  CurriculumTracker t(Schedule(0.8, 4), 0, 6);
  for (bool s : {true, false, false, true, true, true}) EXPECT_FALSE(t.Observe(s, 0)) << s;
  EXPECT_DOUBLE_EQ(t.success_rate(), 0.75);  // the last four: F T T T
  EXPECT_EQ(t.level(), 0);
  EXPECT_TRUE(t.Observe(true, 0));           // T T T T
  EXPECT_EQ(t.level(), 1);
}

TEST(CurriculumTrackerTest, ResultsFromOtherLevelsDoNotCount) {
  CurriculumTracker t(Schedule(0.5, 2), 2, 6);
  EXPECT_FALSE(t.Observe(true, 1));
  EXPECT_FALSE(t.Observe(true, 1));
  EXPECT_EQ(t.level(), 2);
  EXPECT_EQ(t.episodes(), 2u);
  EXPECT_FALSE(t.Observe(true, 2));
  EXPECT_TRUE(t.Observe(true, 2));
  EXPECT_EQ(t.level(), 3);
}

TEST(CurriculumTrackerTest, NeverPassesMaxLevelOrMovesWhenDisabled) {
  CurriculumTracker top(Schedule(0.5, 1), 6, 6);
  EXPECT_FALSE(top.Observe(true, 6));
  EXPECT_EQ(top.level(), 6);
  CurriculumSchedule off = Schedule(0.5, 1);
  off.enabled = false;
  CurriculumTracker fixed(off, 0, 6);
  EXPECT_FALSE(fixed.Observe(true, 0));
  EXPECT_EQ(fixed.level(), 0);
}

}  // namespace
}  // namespace trackgym::learner
