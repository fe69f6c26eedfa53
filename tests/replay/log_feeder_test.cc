// LogFeeder: a logged stream fed into a table at the rate limiter's pace,
// round after round, skipping what does not fit the run.
#include "trackgym/replay/log_feeder.h"

#include <gtest/gtest.h>

#include <thread>

#include "child_process.h"
#include "sample_messages.h"
#include "trackgym/common/poll_until.h"
#include "trackgym/replay/experience_log.h"

namespace trackgym::replay {
namespace {

using namespace std::chrono_literals;
using trackgym::testing::MakeSequence;
using trackgym::testing::SampleModelContract;

class LogFeederTest : public ::testing::Test {
 protected:
  std::string Dir() const { return dir_.path() + "/log"; }

  // `good` sequences of the sample model, then one of another frame size.
  void WriteLog(int good) {
    ExperienceLogWriter writer(Dir(), 1 << 20);
    for (int i = 0; i < good; ++i) ASSERT_TRUE(writer.Append(MakeSequence(3, i)).ok());
    testing::SequenceShape other;
    other.width = 32;
    ASSERT_TRUE(writer.Append(MakeSequence(3, 99, other)).ok());
  }

  static TableConfig Limited(double samples_per_insert) {
    TableConfig config;
    config.samples_per_insert = samples_per_insert;
    config.min_size_to_sample = 4;
    config.error_buffer = 8;
    return config;
  }

  testing::TempDir dir_;
};

TEST_F(LogFeederTest, FeedsEveryFittingRecordOnceARoundAndSkipsTheRest) {
  WriteLog(10);
  Table table(Limited(1));
  LogFeeder feeder(Dir(), /*epochs=*/3, &table, SampleModelContract());
  std::thread feeding([&] { EXPECT_TRUE(feeder.Run().ok()); });
  // The learner's side: sampling is what lets the feeder insert on.
  SampledBatch batch;
  ASSERT_TRUE(PollUntil([&] {
    (void)table.Sample(1, 10ms, &batch);
    return feeder.position().fed == 30;
  }, 30s)) << feeder.position().fed;
  feeding.join();
  const LogFeeder::Position p = feeder.position();
  EXPECT_EQ(p.epoch, 3u);
  EXPECT_EQ(p.records_per_epoch, 10u);
  EXPECT_EQ(p.skipped, 3u) << "the other model's record, once a round";
  EXPECT_EQ(table.stats().inserts, 30u);
}

TEST_F(LogFeederTest, WaitsOnTheRateLimiterUntilTheLearnerSamplesAndStopsWhenTold) {
  WriteLog(50);
  Table table(Limited(2));
  LogFeeder feeder(Dir(), /*epochs=*/0, &table, SampleModelContract());
  std::thread feeding([&] { EXPECT_TRUE(feeder.Run().ok()); });
  // Nothing samples: inserts stop where diff = inserts·spi − samples reaches
  // spi·min_size + error_buffer (16: 8 inserts).
  ASSERT_TRUE(PollUntil([&] { return feeder.position().fed == 8; }, 10s)) << feeder.position().fed;
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(feeder.position().fed, 8u) << "held back by the rate limiter";
  SampledBatch batch;
  ASSERT_TRUE(table.Sample(4, 1s, &batch).ok());
  EXPECT_TRUE(PollUntil([&] { return feeder.position().fed == 10; }, 10s)) << "4 samples: 2 inserts more";
  feeder.Stop();
  feeding.join();
  EXPECT_EQ(feeder.position().epoch, 1u);
}

TEST_F(LogFeederTest, ALogWithNothingForThisRunIsAnErrorNotAnEndlessLoop) {
  WriteLog(0);
  Table table(Limited(1));
  LogFeeder feeder(Dir(), /*epochs=*/0, &table, SampleModelContract());
  const Status s = feeder.Run();
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("no record of the log fits this run"), std::string::npos) << s.ToString();
  EXPECT_EQ(LogFeeder(dir_.path() + "/missing", 1, &table, SampleModelContract()).Run().code(),
            StatusCode::kNotFound);
}

}  // namespace
}  // namespace trackgym::replay
