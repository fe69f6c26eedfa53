#include "trackgym/common/logging_config.h"

#include <fastdds/dds/log/Log.hpp>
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

namespace {

// Fast DDS 2.9 warnings that do not mean anything went wrong:
// - a full writer history is how reliable back-pressure shows itself: the
//   write waits and nothing is lost (it warns every second while waiting);
// - the SHM transport warns whenever it recycles a buffer in normal
//   operation, whatever the segment size (Fast DDS issue #6206); reliable
//   topics repair any real loss by retransmission;
// - endpoints of another run (another DDS partition) do not match ours, and
//   Fast DDS warns once per pair when it discovers them;
// - deleting a reader still matched to a writer Fast DDS takes to be in
//   this process unmatches them first, and says so;
// - with DDS Security, submessages that arrive while two participants are
//   still exchanging keys cannot be decoded yet (they are resent).
bool IsBenignFastDdsWarning(const std::string& message) {
  return message.find("Full WriterCache") != std::string::npos ||
         message.find("Buffer is being invalidated") != std::string::npos ||
         message.find("Different Partitions") != std::string::npos ||
         message.find("Automatically unmatching on ~WriterProxy") != std::string::npos ||
         message.find("No key material yet") != std::string::npos;
}

class SpdlogConsumer : public eprosima::fastdds::dds::LogConsumer {
 public:
  void Consume(const eprosima::fastdds::dds::Log::Entry& entry) override {
    using Log = eprosima::fastdds::dds::Log;
    auto level = entry.kind == Log::Error     ? spdlog::level::err
                 : entry.kind == Log::Warning ? spdlog::level::warn
                                              : spdlog::level::debug;
    if (IsBenignFastDdsWarning(entry.message)) level = spdlog::level::debug;
    spdlog::log(level, "Fast DDS [{}] {}", entry.context.category ? entry.context.category : "",
                entry.message);
  }
};

}  // namespace

void RouteFastDdsLogToSpdlog() {
  static std::once_flag once;
  std::call_once(once, [] {
    using Log = eprosima::fastdds::dds::Log;
    Log::ClearConsumers();
    Log::RegisterConsumer(std::make_unique<SpdlogConsumer>());
    Log::SetVerbosity(Log::Warning);
  });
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
  RouteFastDdsLogToSpdlog();
}

}  // namespace trackgym
