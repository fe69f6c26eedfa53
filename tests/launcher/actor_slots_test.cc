// ActorSlots: joining hosts lease the ids after the local actors', keep them
// while they renew, and give them back when they release or go silent.
#include "trackgym/launcher/actor_slots.h"

#include <gtest/gtest.h>

namespace trackgym::launcher {
namespace {

using namespace std::chrono_literals;
using Ids = std::vector<uint32_t>;

TEST(ActorSlotsTest, JoiningHostsGetTheIdsAfterTheLocalActorsLowestFirst) {
  ActorSlots slots(2, 4, 15s);
  const auto t0 = ActorSlots::Clock::now();
  EXPECT_EQ(slots.num_actors(), 6);
  EXPECT_EQ(slots.Request(7, "a", 2, t0).actor_ids, (Ids{2, 3}));
  EXPECT_EQ(slots.Request(9, "b", 1, t0).actor_ids, (Ids{4}));
  EXPECT_EQ(slots.free_slots(), 1);
  EXPECT_EQ(slots.Request(7, "a", 2, t0 + 2s).actor_ids, (Ids{2, 3}));  // a renewal: the same ids
  const auto partial = slots.Request(11, "c", 3, t0);
  EXPECT_EQ(partial.actor_ids, (Ids{5}));  // only one was free
  const auto refused = slots.Request(12, "d", 1, t0);
  EXPECT_TRUE(refused.actor_ids.empty());
  EXPECT_NE(refused.refusal.find("all 4 remote actor slots are taken"), std::string::npos) << refused.refusal;
  EXPECT_EQ(slots.RemoteActorsByHost(), (std::map<std::string, int>{{"a", 2}, {"b", 1}, {"c", 1}}));
}

TEST(ActorSlotsTest, ReleasedAndSilentLeasesFreeTheirIds) {
  ActorSlots slots(1, 3, 15s);
  const auto t0 = ActorSlots::Clock::now();
  slots.Request(1, "a", 2, t0);
  slots.Request(2, "b", 1, t0);
  EXPECT_EQ(slots.free_slots(), 0);
  slots.Request(1, "a", 0, t0 + 1s);  // a released its ids
  EXPECT_EQ(slots.free_slots(), 2);
  slots.Request(3, "c", 1, t0 + 10s);
  EXPECT_TRUE(slots.Expire(t0 + 15s).empty());  // b was renewed exactly 15 s ago
  EXPECT_EQ(slots.Expire(t0 + 16s), (std::vector<std::string>{"b"}));
  EXPECT_EQ(slots.free_slots(), 2);
  EXPECT_EQ(slots.Request(4, "d", 3, t0 + 16s).actor_ids, (Ids{2, 3}));  // 1 is still c's
}

}  // namespace
}  // namespace trackgym::launcher
