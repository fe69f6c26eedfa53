// DurableFileWriter: a file streamed in pieces is exactly their
// concatenation, with its size and CRC known without reading it back; a
// writer that fails or is dropped before Finish leaves no file.
#include "trackgym/common/durable_file_writer.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <random>
#include <string>

#include "child_process.h"
#include "small_disk.h"
#include "text_file.h"
#include "trackgym/common/checksum.h"

namespace trackgym {
namespace {

namespace fs = std::filesystem;
using testing::ReadTextFile;
using testing::TempDir;

std::string RandomBytes(size_t n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::string s(n, '\0');
  for (char& c : s) c = static_cast<char>(rng());
  return s;
}

TEST(DurableFileWriterTest, AStreamedFileIsItsPiecesInOrderWithTheirSizeAndCrc) {
  TempDir dir;
  const std::string path = dir.path() + "/table.bin";
  // Pieces smaller than, around and larger than the writer's 4 MiB buffer.
  const std::vector<size_t> sizes = {0, 17, 3 << 20, (1 << 20) + 5, 9 << 20, 1, 4 << 20};
  std::string whole;
  DurableFileWriter file(path);
  for (size_t i = 0; i < sizes.size(); ++i) {
    const std::string piece = RandomBytes(sizes[i], static_cast<uint32_t>(i));
    whole += piece;
    ASSERT_TRUE(file.Append(piece).ok());
  }
  ASSERT_TRUE(file.Finish().ok());
  EXPECT_EQ(file.size(), whole.size());
  EXPECT_EQ(file.crc32(), Crc32(whole.data(), whole.size()));
  EXPECT_TRUE(ReadTextFile(path) == whole) << "the file differs from its pieces";
}

TEST(DurableFileWriterTest, AWriterDroppedBeforeFinishLeavesNoFile) {
  TempDir dir;
  const std::string path = dir.path() + "/table.bin";
  {
    DurableFileWriter file(path);
    ASSERT_TRUE(file.Append("half of it").ok());
    EXPECT_TRUE(fs::exists(path));
  }
  EXPECT_FALSE(fs::exists(path));
}

TEST(DurableFileWriterTest, AFileThatCannotBeCreatedFailsEveryCallNamingThePath) {
  DurableFileWriter file("/nonexistent-dir/table.bin");
  const Status s = file.Append("x");
  EXPECT_EQ(s.code(), StatusCode::kInternal);
  EXPECT_NE(s.message().find("/nonexistent-dir/table.bin"), std::string::npos) << s.ToString();
  EXPECT_NE(s.message().find("No such file or directory"), std::string::npos) << s.ToString();
  EXPECT_EQ(file.Finish().message(), s.message());
}

TEST(DurableFileWriterTest, OnAFullDiskItFailsWithTheReasonAndLeavesNoFile) {
  if (::geteuid() != 0) GTEST_SKIP() << "needs root to mount a small tmpfs";
  TempDir dir;
  const std::string disk = dir.path() + "/disk";
  const testing::SmallDisk small(disk, "1m");
  ASSERT_TRUE(small.mounted());
  const std::string path = disk + "/table.bin";
  DurableFileWriter file(path);
  Status s;
  for (int i = 0; i < 96 && s.ok(); ++i) s = file.Append(RandomBytes(64 << 10, static_cast<uint32_t>(i)));
  if (s.ok()) s = file.Finish();
  EXPECT_NE(s.message().find("No space left on device"), std::string::npos) << s.ToString();
  EXPECT_FALSE(fs::exists(path));
  EXPECT_EQ(file.Append("more").message(), s.message()) << "a failed writer stays failed";
}

}  // namespace
}  // namespace trackgym
