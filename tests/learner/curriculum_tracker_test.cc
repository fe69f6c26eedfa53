// CurriculumTracker: the level rises after `window` episodes at the current
// level reach the threshold, never past max_level, ignoring other levels.
#include <gtest/gtest.h>

#include "trackgym/learner/curriculum_tracker.h"

#include "trackgym/common/config_error.h"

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

TEST(CurriculumTrackerTest, RehearsalsOfAnotherTaskCountAsEpisodesButNotTowardsTheRate) {
  CurriculumSchedule s = Schedule(0.5, 2);
  s.raise_by_episodes = {4};
  CurriculumTracker t(s, 0, 6);
  EXPECT_FALSE(t.Observe(true, 0, /*of_the_task=*/false));
  EXPECT_FALSE(t.Observe(true, 0, /*of_the_task=*/false));
  EXPECT_EQ(t.level(), 0) << "two successes that were not the task's";
  EXPECT_DOUBLE_EQ(t.success_rate(), 0);
  EXPECT_FALSE(t.Observe(false, 0));
  EXPECT_EQ(t.episodes(), 3u);
  EXPECT_TRUE(t.Observe(false, 0, /*of_the_task=*/false)) << "the 4th episode of the run, by the schedule";
  EXPECT_EQ(t.level(), 1);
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

TEST(CurriculumTrackerTest, AScheduleInEpisodesRaisesTheLevelWhateverTheSuccess) {
  CurriculumSchedule s = Schedule(1.0, 1000);  // the success rule never fires here
  s.raise_by_episodes = {3, 5};
  CurriculumTracker t(s, 0, 6);
  EXPECT_FALSE(t.Observe(false, 0));
  EXPECT_FALSE(t.Observe(false, 0));
  EXPECT_TRUE(t.Observe(false, 0));  // the 3rd episode
  EXPECT_EQ(t.level(), 1);
  EXPECT_FALSE(t.Observe(false, 0));
  EXPECT_TRUE(t.Observe(false, 1));  // the 5th
  EXPECT_EQ(t.level(), 2);
  for (int i = 0; i < 10; ++i) EXPECT_FALSE(t.Observe(false, 2));  // no entry left
  EXPECT_EQ(t.level(), 2);
}

TEST(CurriculumTrackerTest, ASuccessfulRunRisesBeforeItsSchedule) {
  CurriculumSchedule s = Schedule(0.5, 2);
  s.raise_by_episodes = {100, 200};
  CurriculumTracker t(s, 0, 6);
  EXPECT_FALSE(t.Observe(true, 0));
  EXPECT_TRUE(t.Observe(true, 0));
  EXPECT_EQ(t.level(), 1);
}

TEST(CurriculumTrackerTest, AResumedRunStartsAtTheLevelItsEpisodeCountIsScheduledFor) {
  CurriculumSchedule s = Schedule(1.0, 1000);
  s.raise_by_episodes = {10, 20, 30};
  EXPECT_EQ(CurriculumTracker(s, 0, 6, 25).level(), 2);
  EXPECT_EQ(CurriculumTracker(s, 3, 6, 25).level(), 3);  // a level won by success is kept
  EXPECT_EQ(CurriculumTracker(s, 0, 1, 25).level(), 1);  // never past max_level
  CurriculumTracker resumed(s, 0, 6, 29);
  EXPECT_TRUE(resumed.Observe(false, 2));
  EXPECT_EQ(resumed.level(), 3);
  EXPECT_EQ(resumed.episodes(), 30u);
  s.enabled = false;
  EXPECT_EQ(CurriculumTracker(s, 0, 6, 25).level(), 0);
}

TEST(CurriculumTrackerTest, AScheduleThatIsNotAscendingIsRefusedByName) {
  CurriculumSchedule s;
  s.raise_by_episodes = {200, 100};
  try {
    s.Validate();
    FAIL() << "accepted " << s.raise_by_episodes[0] << ", " << s.raise_by_episodes[1];
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "raise_by_episodes");
    EXPECT_EQ(e.value(), "100");
  }
}

}  // namespace
}  // namespace trackgym::learner
