#pragma once
// LoggingConfig and the process-wide spdlog setup.

#include <string>

namespace trackgym {

struct LoggingConfig {
  // trace, debug, info, warn, error, critical, off
  std::string level = "info";
  // Also log to this file (appended). Empty: console only.
  std::string file;

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("level", &level);
    a->Visit("file", &file);
  }
  void Validate() const;
};

// Sets up the default spdlog logger: stderr plus the optional file, named
// after the process (`name`), and routes Fast DDS's own log there. Call once
// from main.
void InitLogging(const LoggingConfig& config, const std::string& name);

// Sends Fast DDS log entries (warnings and errors) to the default spdlog
// logger instead of stdout. Idempotent.
void RouteFastDdsLogToSpdlog();

}  // namespace trackgym
