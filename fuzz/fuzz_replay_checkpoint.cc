// Any bytes as a replay checkpoint's table.bin, with a DONE marker that
// matches them (so the parser behind the CRC is what is tried): Restore
// loads it or refuses it with kDataLoss, and a restored table samples.
#include <cstdint>
#include <fstream>
#include <string>

#include "scratch_dir.h"
#include "trackgym/common/checksum.h"
#include "trackgym/replay/table.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  {
    std::ofstream table(trackgym::fuzz::ScratchDir() + "/table.bin", std::ios::binary | std::ios::trunc);
    table.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    std::ofstream done(trackgym::fuzz::ScratchDir() + "/DONE", std::ios::trunc);
    done << size << ' ' << std::hex << trackgym::Crc32(data, size) << '\n';
  }
  trackgym::replay::TableConfig config;
  config.min_size_to_sample = 1;
  config.error_buffer = 1e9;
  trackgym::replay::Table table(config);
  if (table.Restore(trackgym::fuzz::ScratchDir()).ok() && table.stats().items > 0) {
    trackgym::replay::SampledBatch batch;
    (void)table.Sample(4, std::chrono::milliseconds(0), &batch);
  }
  return 0;
}
