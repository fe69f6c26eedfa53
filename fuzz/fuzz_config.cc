// Any text as a run's YAML config file: loading it gives a valid config or
// a ConfigError naming the key and the file, never another exception or a
// crash (a `base:` naming the file itself included).
#include <cstdint>
#include <fstream>
#include <string>

#include "scratch_dir.h"
#include "trackgym/common/config_error.h"
#include "trackgym/common/config_loader.h"
#include "trackgym/run/run_config.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = trackgym::fuzz::ScratchDir() + "/run.yaml";
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    (void)trackgym::LoadConfig<trackgym::run::RunConfig>(path);
  } catch (const trackgym::ConfigError&) {
  }
  return 0;
}
