// WriteFileDurably / ReplaceFileAtomically / PublishDirectory: what a reader
// finds after a failed write — the old file whole, or nothing — never part.
#include "trackgym/common/durable_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "child_process.h"
#include "small_disk.h"
#include "text_file.h"

namespace trackgym {
namespace {

namespace fs = std::filesystem;
using testing::ReadTextFile;
using testing::TempDir;

TEST(DurableFileTest, ReplacesWholeAndLeavesNoTemporaryFile) {
  TempDir dir;
  const std::string path = dir.path() + "/state.yaml";
  ASSERT_TRUE(ReplaceFileAtomically(path, "first\n").ok());
  ASSERT_TRUE(ReplaceFileAtomically(path, "second\n").ok());
  EXPECT_EQ(ReadTextFile(path), "second\n");
  EXPECT_FALSE(fs::exists(path + ".tmp"));
}

TEST(DurableFileTest, AWriteThatCannotStartNamesThePathAndTheReason) {
  const Status s = WriteFileDurably("/nonexistent-dir/x", "data");
  EXPECT_EQ(s.code(), StatusCode::kInternal);
  EXPECT_NE(s.message().find("/nonexistent-dir/x"), std::string::npos);
  EXPECT_NE(s.message().find("No such file or directory"), std::string::npos) << s.ToString();
}

TEST(DurableFileTest, OnAFullDiskTheOldFileStaysWholeAndNothingIsLeft) {
  if (::geteuid() != 0) GTEST_SKIP() << "needs root to mount a small tmpfs";
  TempDir dir;
  const std::string disk = dir.path() + "/disk";
  const testing::SmallDisk small(disk, "64k");
  ASSERT_TRUE(small.mounted());
  const std::string path = disk + "/training_state.yaml";
  EXPECT_TRUE(ReplaceFileAtomically(path, "curriculum_level: 2\n").ok());
  const Status full = ReplaceFileAtomically(path, std::string(1 << 20, 'x'));
  EXPECT_NE(full.message().find("No space left on device"), std::string::npos) << full.ToString();
  EXPECT_EQ(ReadTextFile(path), "curriculum_level: 2\n");
  EXPECT_FALSE(fs::exists(path + ".tmp"));

  ASSERT_TRUE(fs::create_directories(disk + "/checkpoint-7.tmp"));
  ASSERT_TRUE(PublishDirectory(disk + "/checkpoint-7.tmp", disk + "/checkpoint-7").ok());
  EXPECT_TRUE(fs::is_directory(disk + "/checkpoint-7"));
  EXPECT_FALSE(fs::exists(disk + "/checkpoint-7.tmp"));
}

}  // namespace
}  // namespace trackgym
