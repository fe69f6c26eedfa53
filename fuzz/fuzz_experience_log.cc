// Any bytes as an experience-log segment: the reader delivers the records
// that decode (then validated as the replay server does), reports the rest,
// and never crashes.
#include <cstdint>
#include <fstream>
#include <string>

#include "scratch_dir.h"
#include "trackgym/common/message_validation.h"
#include "trackgym/replay/experience_log.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  {
    std::ofstream out(trackgym::fuzz::ScratchDir() + "/segment-000001.log", std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  trackgym::replay::LogReadReport report;
  (void)trackgym::replay::ReadExperienceLog(
      trackgym::fuzz::ScratchDir(),
      [](trackgym::msg::Sequence&& s) {
        (void)trackgym::ValidateSequence(s);
        return true;
      },
      &report);
  return 0;
}
