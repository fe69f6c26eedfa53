#include "trackgym/common/fast_dds_log.h"

#include <fastdds/dds/log/Log.hpp>
#include <spdlog/spdlog.h>

#include <mutex>
#include <string>

#include "trackgym/common/logging_config.h"

namespace trackgym {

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
    AddLogFlush([] { eprosima::fastdds::dds::Log::Flush(); });
  });
}

}  // namespace trackgym
