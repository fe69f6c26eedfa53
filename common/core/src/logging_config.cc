#include "trackgym/common/logging_config.h"

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <mutex>
#include <vector>

#include "trackgym/common/config_error.h"

namespace trackgym {

void LoggingConfig::Validate() const {
  const auto parsed = spdlog::level::from_str(level);
  // from_str maps anything unknown to "off": only accept "off" when written so.
  ConfigCheck(parsed != spdlog::level::off || level == "off", "level", level,
              "must be one of trace, debug, info, warn, error, critical, off");
}

void InitLogging(const LoggingConfig& config, const std::string& name) {
  std::vector<spdlog::sink_ptr> sinks;
  sinks.push_back(std::make_shared<spdlog::sinks::stderr_color_sink_mt>());
  if (!config.file.empty()) {
    sinks.push_back(std::make_shared<spdlog::sinks::basic_file_sink_mt>(config.file));
  }
  auto logger = std::make_shared<spdlog::logger>(name, sinks.begin(), sinks.end());
  logger->set_level(spdlog::level::from_str(config.level));
  logger->set_pattern("%Y-%m-%d %H:%M:%S.%e %n[%P] %^%l%$ %v");
  logger->flush_on(spdlog::level::warn);
  spdlog::set_default_logger(logger);
}

namespace {

std::mutex flush_mutex;
std::vector<void (*)()>& LogFlushes() {
  static std::vector<void (*)()> flushes;
  return flushes;
}

}  // namespace

void AddLogFlush(void (*flush)()) {
  std::lock_guard<std::mutex> lock(flush_mutex);
  LogFlushes().push_back(flush);
}

void FlushLogs() {
  std::vector<void (*)()> flushes;
  {
    std::lock_guard<std::mutex> lock(flush_mutex);
    flushes = LogFlushes();
  }
  for (auto* flush : flushes) flush();
  spdlog::default_logger()->flush();
}

}  // namespace trackgym
