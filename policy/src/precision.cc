#include "trackgym/policy/precision.h"

namespace trackgym::policy {

bool CpuHasNativeBfloat16() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx512bf16") || __builtin_cpu_supports("amx-bf16");
}

std::string ResolvePrecision(const std::string& precision, bool native_bfloat16) {
  if (precision != "auto") return precision;
  return native_bfloat16 ? "bfloat16" : "float32";
}

}  // namespace trackgym::policy
