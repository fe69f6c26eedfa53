#include "trackgym/policy/precision.h"

#include <ATen/autocast_mode.h>

#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "trackgym/policy/precision_scope.h"

namespace trackgym::policy {
namespace {

// The CPU flags the kernel reports for the first processor.
std::set<std::string> KernelCpuFlags() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpuinfo, line)) {
    if (line.rfind("flags", 0) != 0) continue;
    std::istringstream words(line.substr(line.find(':') + 1));
    std::set<std::string> flags;
    for (std::string flag; words >> flag;) flags.insert(flag);
    return flags;
  }
  return {};
}

TEST(PrecisionTest, AutoIsBfloat16OnlyWhereTheCpuHasItNatively) {
  EXPECT_EQ(ResolvePrecision("auto", true), "bfloat16");
  EXPECT_EQ(ResolvePrecision("auto", false), "float32");
}

TEST(PrecisionTest, AnExplicitPrecisionIsKeptOnEveryCpu) {
  for (bool native : {false, true}) {
    EXPECT_EQ(ResolvePrecision("float32", native), "float32");
    EXPECT_EQ(ResolvePrecision("bfloat16", native), "bfloat16");
  }
}

TEST(PrecisionTest, NativeBfloat16IsWhatTheKernelReportsForThisCpu) {
  const std::set<std::string> flags = KernelCpuFlags();
  ASSERT_TRUE(flags.count("sse2")) << "no flags line in /proc/cpuinfo";
  EXPECT_EQ(CpuHasNativeBfloat16(), flags.count("avx512_bf16") > 0 || flags.count("amx_bf16") > 0);
}

TEST(PrecisionTest, AScopeTurnsAutocastOnForBfloat16AndOffAgain) {
  {
    const PrecisionScope scope("bfloat16");
    EXPECT_TRUE(scope.bfloat16());
    EXPECT_TRUE(at::autocast::is_cpu_enabled());
    EXPECT_EQ(at::autocast::get_autocast_cpu_dtype(), at::kBFloat16);
  }
  EXPECT_FALSE(at::autocast::is_cpu_enabled());
  {
    const PrecisionScope scope("float32");
    EXPECT_FALSE(scope.bfloat16());
    EXPECT_FALSE(at::autocast::is_cpu_enabled());
  }
  const PrecisionScope scope("auto");
  EXPECT_EQ(scope.bfloat16(), CpuHasNativeBfloat16());
  EXPECT_EQ(at::autocast::is_cpu_enabled(), CpuHasNativeBfloat16());
}

}  // namespace
}  // namespace trackgym::policy
