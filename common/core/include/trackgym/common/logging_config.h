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
// after the process (`name`). Call once from main. Libraries that log
// through their own machinery (Fast DDS: RouteFastDdsLogToSpdlog, called by
// every DdsParticipant) route it to this logger themselves.
void InitLogging(const LoggingConfig& config, const std::string& name);

// Registers a flush of a log source that delivers to spdlog asynchronously.
// Thread-safe; a flush stays registered for the life of the process.
void AddLogFlush(void (*flush)());

// Delivers what every registered source still holds, then flushes the
// default logger. Any thread.
void FlushLogs();

}  // namespace trackgym
