#pragma once
// Durations as users type them on the command line. Pure; thread-safe.

#include <string>

namespace trackgym::launcher {

// "90", "90s", "1.5s", "30m", "1h", "1h30m" → seconds. Throws ConfigError
// naming `flag` for anything else, and for zero.
double ParseDuration(const std::string& text, const std::string& flag = "--duration");

// Seconds as h:mm:ss, rounded to the second ("1:02:05").
std::string FormatHms(double seconds);

}  // namespace trackgym::launcher
