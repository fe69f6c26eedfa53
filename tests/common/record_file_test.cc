// RecordFile: a run's metrics and episode rows stay whole lines in order,
// whatever a full disk or a killed writer did to the file.
#include "trackgym/common/record_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <string>

#include "child_process.h"
#include "small_disk.h"
#include "text_file.h"

namespace trackgym {
namespace {

using testing::ReadTextFile;
using testing::TempDir;

TEST(RecordFileTest, RecordsBecomeLinesInOrderAndATornLastLineIsEndedFirst) {
  TempDir dir;
  const std::string path = dir.path() + "/metrics.jsonl";
  {
    RecordFile file(path);
    file.Append("{\"updates\":1}");
    file.Append("{\"updates\":2}\n");
    EXPECT_EQ(ReadTextFile(path), "") << "Append only queues";
    ASSERT_TRUE(file.Flush().ok());
  }
  EXPECT_EQ(ReadTextFile(path), "{\"updates\":1}\n{\"updates\":2}\n");
  std::ofstream(path, std::ios::app) << "{\"upd";  // a writer killed mid-record
  {
    RecordFile file(path);
    file.Append("{\"updates\":3}");
  }  // the destructor flushes
  EXPECT_EQ(ReadTextFile(path), "{\"updates\":1}\n{\"updates\":2}\n{\"upd\n{\"updates\":3}\n");
}

TEST(RecordFileTest, BeyondItsMemoryBoundTheOldestQueuedRecordsAreDroppedAndCounted) {
  TempDir dir;
  RecordFile file(dir.path() + "/episodes.csv", /*max_pending_bytes=*/10);
  for (const char* row : {"1,a", "2,b", "3,c", "4,d"}) file.Append(row);
  EXPECT_EQ(file.pending_records(), 2u);
  EXPECT_EQ(file.dropped_records(), 2u);
  ASSERT_TRUE(file.Flush().ok());
  EXPECT_EQ(ReadTextFile(file.path()), "3,c\n4,d\n");
}

TEST(RecordFileTest, OnAFullDiskRecordsWaitWholeAndGoOutInOrderOnceThereIsRoom) {
  if (::geteuid() != 0) GTEST_SKIP() << "needs root to mount a small tmpfs";
  TempDir dir;
  const std::string disk = dir.path() + "/disk";
  const testing::SmallDisk small(disk, "256k");
  ASSERT_TRUE(small.mounted());
  const std::string path = disk + "/episodes.csv";
  RecordFile file(path);
  file.Append("header");
  ASSERT_TRUE(file.Flush().ok());
  small.Fill();

  // Larger than what is left of the file's last page: part of it would fit.
  const std::string big(10000, 'r');
  file.Append(big);
  file.Append("after");
  const Status full = file.Flush();
  EXPECT_EQ(full.code(), StatusCode::kInternal);
  EXPECT_NE(full.message().find(path), std::string::npos) << full.ToString();
  EXPECT_NE(full.message().find("No space left on device"), std::string::npos) << full.ToString();
  EXPECT_EQ(ReadTextFile(path), "header\n") << "nothing of a record that did not fit";
  EXPECT_EQ(file.pending_records(), 2u);

  small.Unfill();
  ASSERT_TRUE(file.Flush().ok());
  EXPECT_EQ(ReadTextFile(path), "header\n" + big + "\nafter\n");
  EXPECT_EQ(file.dropped_records(), 0u);
}

}  // namespace
}  // namespace trackgym
