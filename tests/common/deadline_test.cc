// Deadlines from config periods: "never" stays in the future, and the first
// checkpoint of a run comes within a minute.
#include "trackgym/common/deadline.h"

#include <gtest/gtest.h>

#include <limits>

namespace trackgym {
namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

TEST(DeadlineTest, AHugeOrInfinitePeriodIsFarInTheFutureNotAnOverflowIntoThePast) {
  const auto now = Clock::now();
  for (double never : {1e10, 1e300, std::numeric_limits<double>::infinity()}) {
    EXPECT_GT(After(now, never), now + 24h * 365 * 30) << never;
  }
  EXPECT_EQ(After(now, 2.5), now + 2500ms);
  EXPECT_EQ(After(now, -1), now);
}

TEST(DeadlineTest, TheFirstCheckpointComesWithinAMinute) {
  const auto start = Clock::now();
  EXPECT_EQ(FirstCheckpointAfter(start, 300), start + 60s);
  EXPECT_EQ(FirstCheckpointAfter(start, 20), start + 20s);
  EXPECT_EQ(FirstCheckpointAfter(start, 1e10), start + 60s);
}

}  // namespace
}  // namespace trackgym
