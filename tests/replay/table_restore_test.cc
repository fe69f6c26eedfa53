// Filling a table from an experience log at start-up: only what the run's
// model takes goes in (the same admission as live experience), and a restore
// replays the log from where its checkpoint says.
#include "trackgym/replay/table_restore.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "child_process.h"
#include "sample_messages.h"
#include "trackgym/replay/experience_log.h"

namespace trackgym::replay {
namespace {

using trackgym::testing::MakeSequence;
using trackgym::testing::SampleModelContract;

class TableRestoreTest : public ::testing::Test {
 protected:
  std::string LogDir() const { return dir_.path() + "/log"; }

  // A checkpoint directory whose LOG_FROM names `segment`.
  std::string CheckpointLoggingFrom(uint64_t segment) const {
    const std::string checkpoint = dir_.path() + "/checkpoint-1";
    std::filesystem::create_directories(checkpoint);
    std::ofstream(checkpoint + "/" + kLogFromFile) << segment << "\n";
    return checkpoint;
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

}  // namespace
}  // namespace trackgym::replay
