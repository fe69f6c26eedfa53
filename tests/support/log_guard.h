#pragma once
// TrackGymTest: a fixture that fails the test on any warning or error logged
// by our code or by Fast DDS (routed through spdlog), unless the test said
// beforehand that it expects a message containing some text.

#include <gtest/gtest.h>
#include <spdlog/sinks/base_sink.h>

#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace trackgym::testing {

class CapturingSink : public spdlog::sinks::base_sink<std::mutex> {
 public:
  std::vector<std::string> TakeMessages();

 protected:
  void sink_it_(const spdlog::details::log_msg& msg) override;
  void flush_() override {}

 private:
  std::vector<std::string> messages_;
};

class TrackGymTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;
  // Warnings and errors containing `text` do not fail this test.
  void ExpectLogContaining(const std::string& text) { expected_.push_back(text); }

 private:
  std::shared_ptr<CapturingSink> sink_;
  std::vector<std::string> expected_;
};

}  // namespace trackgym::testing
