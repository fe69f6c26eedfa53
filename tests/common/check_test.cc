// TRACKGYM_CHECK: on in the build the tests run (the default build defines
// NDEBUG), naming the condition, the place and the message.
#include <gtest/gtest.h>

#include <string>

#include "trackgym/common/check.h"

namespace trackgym {
namespace {

int Halve(int even) {
  TRACKGYM_CHECK(even % 2 == 0, "Halve() of an odd number " + std::to_string(even));
  return even / 2;
}

TEST(CheckDeathTest, AFailedCheckAbortsNamingTheConditionThePlaceAndTheMessage) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EQ(Halve(8), 4);
  EXPECT_DEATH(Halve(7), "check failed: even % 2 == 0 at .*check_test.cc:[0-9]+: Halve\\(\\) of an odd number 7");
}

TEST(CheckTest, AHoldingCheckEvaluatesItsMessageNever) {
  int built = 0;
  auto message = [&] {
    ++built;
    return std::string("never");
  };
  for (int i = 0; i < 3; ++i) TRACKGYM_CHECK(i < 3, message());
  EXPECT_EQ(built, 0);
}

}  // namespace
}  // namespace trackgym
