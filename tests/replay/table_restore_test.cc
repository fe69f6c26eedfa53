// Filling a table at start-up: only what the run's model takes goes in from
// a log (the same admission as live experience), a restore replays the log
// from where its checkpoint says, and checkpoints that exist but do not load
// stop the start instead of serving an empty table.
#include "trackgym/replay/table_restore.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "child_process.h"
#include "log_guard.h"
#include "sample_messages.h"
#include "trackgym/replay/experience_log.h"

namespace trackgym::replay {
namespace {

using trackgym::testing::MakeSequence;
using trackgym::testing::SampleModelContract;

class TableRestoreTest : public testing::TrackGymTest {
 protected:
  std::string LogDir() const { return dir_.path() + "/log"; }

  // A checkpoint directory whose LOG_FROM names `segment`.
  std::string CheckpointLoggingFrom(uint64_t segment) const {
    const std::string checkpoint = dir_.path() + "/checkpoint-1";
    std::filesystem::create_directories(checkpoint);
    std::ofstream(checkpoint + "/" + kLogFromFile) << segment << "\n";
    return checkpoint;
  }

  ReplayConfig Config() const {
    ReplayConfig config;
    config.checkpoint_dir = dir_.path() + "/checkpoints";
    config.log_dir = LogDir();
    return config;
  }

  testing::TempDir dir_;
};

TEST_F(TableRestoreTest, APreloadInsertsWhatFitsTheModelAndRefusesAnotherModelsSequences) {
  {
    ExperienceLogWriter writer(LogDir(), 1 << 20);
    testing::SequenceShape other;
    other.width = 32;
    for (int i = 0; i < 5; ++i) ASSERT_TRUE(writer.Append(MakeSequence(3, i)).ok());
    ASSERT_TRUE(writer.Append(MakeSequence(3, 99, other)).ok());
    ASSERT_TRUE(writer.Append(MakeSequence(3, 100, other)).ok());
  }
  Table table(TableConfig{});
  PreloadReport report;
  ASSERT_TRUE(PreloadLog(LogDir(), SampleModelContract(), &table, &report).ok());
  EXPECT_EQ(report.log.records, 7u);
  EXPECT_EQ(report.inserted, 5u);
  EXPECT_EQ(report.refused, 2u);
  EXPECT_EQ(report.first_refusal, "frame size not the model's");
  EXPECT_EQ(table.stats().items, 5u) << "the other model's sequences are not in the table";
}

TEST_F(TableRestoreTest, ARestoreReplaysTheLogFromTheSegmentItsCheckpointNames) {
  uint64_t after_checkpoint = 0;
  {
    ExperienceLogWriter writer(LogDir(), 1 << 20);
    for (int i = 0; i < 3; ++i) ASSERT_TRUE(writer.Append(MakeSequence(3, i)).ok());
    ASSERT_TRUE(writer.StartNewSegment(&after_checkpoint).ok());
    for (int i = 3; i < 5; ++i) ASSERT_TRUE(writer.Append(MakeSequence(3, i)).ok());
  }
  Table table(TableConfig{});
  PreloadReport report;
  ASSERT_TRUE(
      ReplayLogAfter(CheckpointLoggingFrom(after_checkpoint), LogDir(), SampleModelContract(), &table, &report).ok());
  EXPECT_EQ(report.inserted, 2u) << "only what was logged after the checkpoint";
  EXPECT_EQ(table.stats().items, 2u);
}

TEST_F(TableRestoreTest, ACheckpointThatDoesNotSayWhereTheLogWasReplaysNothing) {
  const std::string checkpoint = dir_.path() + "/checkpoint-1";
  std::filesystem::create_directories(checkpoint);
  Table table(TableConfig{});
  PreloadReport report;
  const Status s = ReplayLogAfter(checkpoint, LogDir(), SampleModelContract(), &table, &report);
  EXPECT_EQ(s.code(), StatusCode::kNotFound);
  EXPECT_EQ(table.stats().items, 0u);
}

TEST_F(TableRestoreTest, AStartUpRestoreTakesTheNewestCheckpointThenWhatWasLoggedAfterIt) {
  const ReplayConfig config = Config();
  const std::string checkpoint = config.checkpoint_dir + "/checkpoint-1";
  {
    Table served(TableConfig{});
    for (int i = 0; i < 3; ++i) served.Preload(MakeSequence(7, i));
    ASSERT_TRUE(served.Checkpoint(checkpoint).ok());
  }
  {
    ExperienceLogWriter writer(LogDir(), 1 << 20);
    for (int i = 0; i < 3; ++i) ASSERT_TRUE(writer.Append(MakeSequence(7, i)).ok());
    uint64_t after_checkpoint = 0;
    ASSERT_TRUE(writer.StartNewSegment(&after_checkpoint).ok());
    std::ofstream(checkpoint + "/" + kLogFromFile) << after_checkpoint << "\n";
    for (int i = 3; i < 5; ++i) ASSERT_TRUE(writer.Append(MakeSequence(7, i)).ok());
  }
  Table table(TableConfig{});
  StartupFill fill;
  fill.restore = true;
  ASSERT_TRUE(FillTableAtStartup(fill, config, SampleModelContract(), &table).ok());
  EXPECT_EQ(table.stats().items, 5u) << "3 from the checkpoint, 2 logged after it, none twice";
}

TEST_F(TableRestoreTest, CheckpointsThatExistButDoNotLoadStopTheStartInsteadOfServingAnEmptyTable) {
  const ReplayConfig config = Config();
  const std::string checkpoint = config.checkpoint_dir + "/checkpoint-1";
  std::filesystem::create_directories(checkpoint);
  std::ofstream(checkpoint + "/table.bin") << "not a table";
  std::ofstream(checkpoint + "/" + kTableCheckpointMarker) << "11 0\n";
  ExpectLogContaining("skipping checkpoint");
  Table table(TableConfig{});
  StartupFill fill;
  fill.restore = true;
  const Status s = FillTableAtStartup(fill, config, SampleModelContract(), &table);
  EXPECT_EQ(s.code(), StatusCode::kDataLoss) << s.ToString();
  EXPECT_NE(s.message().find(config.checkpoint_dir), std::string::npos) << s.message();
}

TEST_F(TableRestoreTest, ARestoreWithNoCheckpointYetStartsEmptyAndSaysSo) {
  ExpectLogContaining("starting empty");
  Table table(TableConfig{});
  StartupFill fill;
  fill.restore = true;
  EXPECT_TRUE(FillTableAtStartup(fill, Config(), SampleModelContract(), &table).ok());
  EXPECT_EQ(table.stats().items, 0u);
}

TEST_F(TableRestoreTest, APreloadOfAMissingLogStopsTheStartNamingTheFlag) {
  Table table(TableConfig{});
  StartupFill fill;
  fill.preload_log = dir_.path() + "/no-such-log";
  const Status s = FillTableAtStartup(fill, Config(), SampleModelContract(), &table);
  EXPECT_EQ(s.code(), StatusCode::kNotFound) << s.ToString();
  EXPECT_EQ(s.message().rfind("--preload: ", 0), 0u) << s.message();
}

TEST_F(TableRestoreTest, APreloadAtStartUpRefusesAnotherModelsSequencesAndSaysHowMany) {
  {
    ExperienceLogWriter writer(LogDir(), 1 << 20);
    testing::SequenceShape other;
    other.width = 32;
    ASSERT_TRUE(writer.Append(MakeSequence(3, 0)).ok());
    ASSERT_TRUE(writer.Append(MakeSequence(3, 1, other)).ok());
  }
  ExpectLogContaining("1 logged sequences refused");
  Table table(TableConfig{});
  StartupFill fill;
  fill.preload_log = LogDir();
  EXPECT_TRUE(FillTableAtStartup(fill, Config(), SampleModelContract(), &table).ok());
  EXPECT_EQ(table.stats().items, 1u);
}

}  // namespace
}  // namespace trackgym::replay
