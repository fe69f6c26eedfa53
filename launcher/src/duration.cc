#include "trackgym/launcher/duration.h"

#include <cmath>
#include <cstdio>
#include <regex>

#include "trackgym/common/config_error.h"

namespace trackgym::launcher {

double ParseDuration(const std::string& text, const std::string& flag) {
  static const std::regex kPattern(R"(^(?:(\d+)h)?(?:(\d+)m)?(?:(\d+(?:\.\d+)?)s?)?$)");
  std::smatch m;
  if (text.empty() || !std::regex_match(text, m, kPattern)) {
    throw ConfigError(flag, text, "must look like 90s, 30m, 1h or 1h30m");
  }
  double s = 0;
  if (m[1].matched) s += 3600 * std::stod(m[1]);
  if (m[2].matched) s += 60 * std::stod(m[2]);
  if (m[3].matched) s += std::stod(m[3]);
  if (s <= 0) throw ConfigError(flag, text, "must be positive");
  return s;
}

std::string FormatHms(double seconds) {
  const long s = std::lround(seconds);
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  return buf;
}

}  // namespace trackgym::launcher
