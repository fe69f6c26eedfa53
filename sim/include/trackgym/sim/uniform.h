#pragma once
// A uniform draw in [lo, hi) from a 64-bit engine, the same on every
// standard library (std::uniform_real_distribution is implementation-defined,
// and episodes must replay bit-identically from their seed).

#include <random>

namespace trackgym::sim {

inline double Uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * (static_cast<double>(rng() >> 11) * 0x1.0p-53);
}

}  // namespace trackgym::sim
