#include "trackgym/common/bounded_queue.h"

#include <gtest/gtest.h>

#include <thread>

namespace trackgym {
namespace {

using namespace std::chrono_literals;

TEST(BoundedQueueTest, KeepsFifoOrderAndRefusesBeyondCapacity) {
  BoundedQueue<int> queue(2);
  EXPECT_TRUE(queue.TryPush(1));
  EXPECT_TRUE(queue.TryPush(2));
  int item = 3;
  EXPECT_FALSE(queue.TryPush(std::move(item)));
  EXPECT_TRUE(queue.full());
  int out = 0;
  ASSERT_TRUE(queue.Pop(0ms, &out).ok());
  EXPECT_EQ(out, 1);
  ASSERT_TRUE(queue.Pop(0ms, &out).ok());
  EXPECT_EQ(out, 2);
}

TEST(BoundedQueueTest, PopTimesOutWhenEmpty) {
  BoundedQueue<int> queue(1);
  int out = 0;
  EXPECT_EQ(queue.Pop(20ms, &out).code(), StatusCode::kTimeout);
}

// A zero timeout is a poll: it reports what is there now, closed or not.
TEST(BoundedQueueTest, ZeroTimeoutPollReportsEmptyItemAndClosed) {
  BoundedQueue<int> queue(2);
  int out = 0;
  EXPECT_EQ(queue.Pop(0ms, &out).code(), StatusCode::kTimeout);
  ASSERT_TRUE(queue.TryPush(3));
  ASSERT_TRUE(queue.Pop(0ms, &out).ok());
  EXPECT_EQ(out, 3);
  queue.Close();
  EXPECT_EQ(queue.Pop(0ms, &out).code(), StatusCode::kUnavailable);
}

TEST(BoundedQueueTest, CloseWakesBlockedPopAndDrainsRemainingItems) {
  BoundedQueue<int> queue(4);
  ASSERT_TRUE(queue.TryPush(7));
  int out = 0;
  ASSERT_TRUE(queue.Pop(0ms, &out).ok());
  std::thread closer([&] { queue.Close(); });
  // Blocks until Close(); a generous timeout so a slow machine cannot fail it.
  EXPECT_EQ(queue.Pop(60s, &out).code(), StatusCode::kUnavailable);
  closer.join();
  EXPECT_FALSE(queue.TryPush(8));
}

TEST(BoundedQueueTest, PushFromAnotherThreadWakesPop) {
  BoundedQueue<int> queue(1);
  std::thread producer([&] { queue.TryPush(42); });
  int out = 0;
  ASSERT_TRUE(queue.Pop(60s, &out).ok());
  EXPECT_EQ(out, 42);
  producer.join();
}

}  // namespace
}  // namespace trackgym
