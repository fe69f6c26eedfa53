// SocketBufferWarning: silent when the kernel grants the buffers, else names
// what is short and the command that fixes it.
#include "trackgym/launcher/socket_buffer_check.h"

#include <gtest/gtest.h>

#include <fstream>

#include "child_process.h"

namespace trackgym::launcher {
namespace {

void WriteSysctls(const std::string& dir, long long rmem, long long wmem) {
  std::ofstream(dir + "/rmem_max") << rmem << "\n";
  std::ofstream(dir + "/wmem_max") << wmem << "\n";
}

TEST(SocketBufferCheckTest, EnoughBuffersGiveNoWarning) {
  testing::TempDir dir;
  WriteSysctls(dir.path(), 4194304, 8388608);
  EXPECT_EQ(SocketBufferWarning(4096, dir.path()), "");
}

TEST(SocketBufferCheckTest, AShortBufferIsNamedWithItsValueAndTheFix) {
  testing::TempDir dir;
  WriteSysctls(dir.path(), 212992, 4194304);
  const std::string warning = SocketBufferWarning(4096, dir.path());
  EXPECT_NE(warning.find("net.core.rmem_max is 212992"), std::string::npos) << warning;
  EXPECT_EQ(warning.find("wmem_max"), warning.find("wmem_max=4194304")) << warning;  // only in the fix
  EXPECT_NE(warning.find("sysctl -w net.core.rmem_max=4194304"), std::string::npos) << warning;
}

TEST(SocketBufferCheckTest, UnreadableSettingsAreSaidSo) {
  testing::TempDir dir;
  EXPECT_NE(SocketBufferWarning(4096, dir.path()).find("net.core.rmem_max unreadable"), std::string::npos);
}

}  // namespace
}  // namespace trackgym::launcher
