#include "log_guard.h"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "trackgym/common/logging_config.h"

namespace trackgym::testing {

std::vector<std::string> CapturingSink::TakeMessages() {
  std::lock_guard<std::mutex> lock(mutex_);
  return std::move(messages_);
}

void CapturingSink::sink_it_(const spdlog::details::log_msg& msg) {
  if (msg.level < spdlog::level::warn) return;
  messages_.emplace_back(msg.payload.data(), msg.payload.size());
}

void TrackGymTest::SetUp() {
  sink_ = std::make_shared<CapturingSink>();
  auto console = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
  auto logger = std::make_shared<spdlog::logger>(
      "test", spdlog::sinks_init_list{console, std::static_pointer_cast<spdlog::sinks::sink>(sink_)});
  logger->set_level(spdlog::level::info);
  spdlog::set_default_logger(logger);
}

void TrackGymTest::TearDown() {
  FlushLogs();
  for (const auto& message : sink_->TakeMessages()) {
    bool expected = false;
    for (const auto& text : expected_) expected = expected || message.find(text) != std::string::npos;
    EXPECT_TRUE(expected) << "unexpected warning or error logged: " << message;
  }
}

}  // namespace trackgym::testing
