// The experience log: round trip across segments, torn and corrupt records.
#include "trackgym/replay/experience_log.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "child_process.h"
#include "sample_messages.h"
#include "trackgym/replay/table.h"

namespace trackgym::replay {
namespace {

using trackgym::testing::MakeSequence;
using trackgym::testing::SerializeToBytes;

class ExperienceLogTest : public ::testing::Test {
 protected:
  std::string Dir() const { return dir_.path() + "/log"; }

  void WriteRecords(int n, uint64_t segment_bytes) {
    ExperienceLogWriter writer(Dir(), segment_bytes);
    for (int i = 0; i < n; ++i) ASSERT_TRUE(writer.Append(MakeSequence(2, i * 10)).ok());
  }

  std::vector<msg::Sequence> ReadAll(LogReadReport* report) {
    std::vector<msg::Sequence> out;
    EXPECT_TRUE(ReadExperienceLog(Dir(), [&](msg::Sequence&& s) {
      out.push_back(std::move(s));
      return true;
    }, report).ok());
    return out;
  }

  trackgym::testing::TempDir dir_;
};

TEST_F(ExperienceLogTest, RoundTripAcrossSegmentsIsBitExact) {
  WriteRecords(20, 20000);  // ~6 KB per record: several segments
  EXPECT_GT(LogSegments(Dir()).size(), 3u);
  LogReadReport report;
  const auto read = ReadAll(&report);
  ASSERT_EQ(read.size(), 20u);
  for (int i = 0; i < 20; ++i) EXPECT_EQ(SerializeToBytes(read[i]), SerializeToBytes(MakeSequence(2, i * 10)));
  EXPECT_EQ(report.corrupt + report.torn, 0u);
  // A new writer appends after the existing segments.
  { ExperienceLogWriter more(Dir(), 1 << 20); ASSERT_TRUE(more.Append(MakeSequence(2, 999)).ok()); }
  LogReadReport again;
  EXPECT_EQ(ReadAll(&again).size(), 21u);
}

TEST_F(ExperienceLogTest, TornLastRecordIsReportedAndEverythingBeforeKept) {
  WriteRecords(5, 1 << 20);
  const std::string segment = LogSegments(Dir()).back();
  std::filesystem::resize_file(segment, std::filesystem::file_size(segment) - 100);  // crash mid-write
  LogReadReport report;
  const auto read = ReadAll(&report);
  EXPECT_EQ(read.size(), 4u);
  EXPECT_EQ(report.torn, 1u);
  ASSERT_EQ(report.problems.size(), 1u);
  EXPECT_NE(report.problems[0].find("torn"), std::string::npos);
  EXPECT_EQ(SerializeToBytes(read[3]), SerializeToBytes(MakeSequence(2, 30)));
}

TEST_F(ExperienceLogTest, CorruptRecordIsSkippedAndTheRestRead) {
  WriteRecords(5, 1 << 20);
  const std::string segment = LogSegments(Dir()).back();
  const auto size = std::filesystem::file_size(segment);
  {
    std::fstream f(segment, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(size * 3 / 10));  // inside record 1 (records are equal-sized)
    f.put('\x42');
  }
  LogReadReport report;
  const auto read = ReadAll(&report);
  EXPECT_EQ(read.size(), 4u);
  EXPECT_EQ(report.corrupt, 1u);
  EXPECT_EQ(SerializeToBytes(read[1]), SerializeToBytes(MakeSequence(2, 20)));
}

TEST_F(ExperienceLogTest, GarbageBetweenRecordsIsSkippedToTheNextMarker) {
  WriteRecords(2, 1 << 20);
  { std::ofstream(LogSegments(Dir()).back(), std::ios::app | std::ios::binary) << "garbage-bytes"; }
  { ExperienceLogWriter w(Dir(), 1 << 20); }  // new segment (empty)
  {
    // Append garbage then a good record to the first segment.
    ExperienceLogWriter temp(dir_.path() + "/other", 1 << 20);
    ASSERT_TRUE(temp.Append(MakeSequence(2, 70)).ok());
  }
  std::ifstream good(LogSegments(dir_.path() + "/other").front(), std::ios::binary);
  std::ofstream(LogSegments(Dir()).front(), std::ios::app | std::ios::binary) << good.rdbuf();
  LogReadReport report;
  const auto read = ReadAll(&report);
  ASSERT_EQ(read.size(), 3u);
  EXPECT_EQ(report.corrupt, 1u);
  EXPECT_EQ(SerializeToBytes(read[2]), SerializeToBytes(MakeSequence(2, 70)));
}

TEST_F(ExperienceLogTest, PreloadFillsATableThatBothSidesCanUse) {
  WriteRecords(30, 1 << 20);
  TableConfig config;
  config.min_size_to_sample = 10;
  Table table(config);
  LogReadReport report;
  ASSERT_TRUE(ReadExperienceLog(Dir(), [&](msg::Sequence&& s) {
    table.Preload(std::move(s));
    return true;
  }, &report).ok());
  table.BalanceRateLimiter();
  EXPECT_EQ(table.stats().items, 30u);
  SampledBatch batch;
  using namespace std::chrono_literals;
  EXPECT_TRUE(table.Sample(8, 100ms, &batch).ok());
  EXPECT_TRUE(table.Insert(MakeSequence(2, 5000), 100ms).ok());
}

}  // namespace
}  // namespace trackgym::replay
