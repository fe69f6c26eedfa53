#include "trackgym/common/check.h"

#include <spdlog/spdlog.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace trackgym::internal {

void CheckFailed(const char* condition, const char* file, int line, std::string_view message) {
  const std::string text = std::string("check failed: ") + condition + " at " + file + ":" + std::to_string(line) +
                           ": " + std::string(message);
  std::fprintf(stderr, "%s\n", text.c_str());
  std::fflush(stderr);
  if (auto logger = spdlog::default_logger()) {
    logger->critical("{}", text);
    logger->flush();
  }
  std::abort();
}

}  // namespace trackgym::internal
