#pragma once
// The precision the network passes run in. "auto" picks bfloat16 only where
// the CPU multiplies bfloat16 natively (AVX512-BF16 or AMX-BF16): elsewhere
// LibTorch 1.13 falls back to a reference path — measured on an AVX2-only
// AMD EPYC, 18x slower than float32 (docs/learner.md). Thread-safe; no LibTorch.

#include <string>

namespace trackgym::policy {

// Whether this CPU has AVX512-BF16 or AMX-BF16 (cpuid, read once per call).
bool CpuHasNativeBfloat16();

// "float32" or "bfloat16": the one `precision` ("auto", "float32" or
// "bfloat16", as LearningConfig validated it) stands for on a CPU that does or
// does not have native bfloat16. Explicit settings are kept as they are.
std::string ResolvePrecision(const std::string& precision, bool native_bfloat16);

}  // namespace trackgym::policy
