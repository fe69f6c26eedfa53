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

// One byte of a record's header or payload damaged, as a bad disk or a
// stray write would: the reader recovers every other record, before and
// after, whichever field it hit.
struct Damage {
  const char* name;
  size_t offset;  // within the record: 0-3 marker, 4-7 length (little-endian), 8-11 CRC, then payload
  uint8_t flip;   // the bits flipped in that byte
};

class ExperienceLogDamageTest : public ExperienceLogTest, public ::testing::WithParamInterface<Damage> {};

TEST_P(ExperienceLogDamageTest, EveryOtherRecordIsRecovered) {
  constexpr int kRecords = 20, kDamaged = 7;
  WriteRecords(kRecords, 1 << 24);
  const std::string segment = LogSegments(Dir()).back();
  const size_t record_bytes = std::filesystem::file_size(segment) / kRecords;  // records are equal-sized
  {
    std::fstream f(segment, std::ios::in | std::ios::out | std::ios::binary);
    const auto at = static_cast<std::streamoff>(kDamaged * record_bytes + GetParam().offset);
    f.seekg(at);
    const char byte = static_cast<char>(f.get() ^ GetParam().flip);
    f.seekp(at);
    f.put(byte);
  }
  LogReadReport report;
  const auto read = ReadAll(&report);
  ASSERT_EQ(read.size(), static_cast<size_t>(kRecords - 1)) << report.problems.front();
  EXPECT_EQ(report.corrupt, 1u);
  EXPECT_EQ(report.torn, 0u);
  EXPECT_EQ(report.skipped_bytes, record_bytes);
  ASSERT_EQ(report.problems.size(), 1u);
  EXPECT_NE(report.problems[0].find("@" + std::to_string(kDamaged * record_bytes)), std::string::npos)
      << report.problems[0];
  for (int i = 0, r = 0; i < kRecords; ++i) {
    if (i == kDamaged) continue;
    EXPECT_EQ(SerializeToBytes(read[r++]), SerializeToBytes(MakeSequence(2, i * 10))) << i;
  }
}

INSTANTIATE_TEST_SUITE_P(
    EachField, ExperienceLogDamageTest,
    ::testing::Values(Damage{"marker", 1, 0x20}, Damage{"length_beyond_the_end", 7, 0x40},
                      Damage{"length_off_by_one", 4, 0x01}, Damage{"length_second_byte", 5, 0x10},
                      Damage{"crc", 9, 0x55}, Damage{"payload", 100, 0x42}),
    [](const ::testing::TestParamInfo<Damage>& info) { return std::string(info.param.name); });

TEST_F(ExperienceLogTest, ALengthBeyondTheEndOfTheLastRecordIsTorn) {
  WriteRecords(5, 1 << 20);
  const std::string segment = LogSegments(Dir()).back();
  const size_t record_bytes = std::filesystem::file_size(segment) / 5;
  {
    std::fstream f(segment, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(4 * record_bytes + 6));
    f.put('\x7f');
  }
  LogReadReport report;
  EXPECT_EQ(ReadAll(&report).size(), 4u);
  EXPECT_EQ(report.torn, 1u);
  EXPECT_EQ(report.corrupt, 0u);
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
