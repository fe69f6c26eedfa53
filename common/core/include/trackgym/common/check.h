#pragma once
// TRACKGYM_CHECK(condition, message): TrackGym's assertion for bugs — a
// broken contract between our own parts (Act() twice without Step(), a
// sampler asked for a key it never held). On in every build type, unlike
// assert(): the default build defines NDEBUG. A failed check logs the
// condition, the place and the message (stderr and the default logger) and
// aborts, so a core dump shows the state.
//
// Not for bad input: configs, files and DDS samples are refused with a
// Status or, at construction and CLI edges, an exception.

#include <string_view>

namespace trackgym::internal {

[[noreturn]] void CheckFailed(const char* condition, const char* file, int line, std::string_view message);

}  // namespace trackgym::internal

#define TRACKGYM_CHECK(condition, message)                                        \
  do {                                                                            \
    if (!(condition)) {                                                           \
      ::trackgym::internal::CheckFailed(#condition, __FILE__, __LINE__, (message)); \
    }                                                                             \
  } while (false)
