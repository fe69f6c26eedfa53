#include "trackgym/replay/log_feeder.h"

#include <chrono>
#include <utility>

#include "trackgym/replay/experience_log.h"

namespace trackgym::replay {

using namespace std::chrono_literals;

LogFeeder::LogFeeder(std::string log_dir, int epochs, Table* table, ModelContract model)
    : log_dir_(std::move(log_dir)), epochs_(epochs), table_(table), model_(std::move(model)) {}

Status LogFeeder::Run() {
  for (uint64_t epoch = 1; !stop_ && (epochs_ == 0 || epoch <= static_cast<uint64_t>(epochs_)); ++epoch) {
    epoch_ = epoch;
    uint64_t fed_this_round = 0;
    bool go_on = true;
    LogReadReport report;
    const Status read = ReadExperienceLog(log_dir_, [&](msg::Sequence&& sequence) {
      if (!ValidateSequenceForModel(sequence, model_).ok()) {
        ++skipped_;
        return true;
      }
      go_on = Feed(std::move(sequence));
      fed_this_round += go_on;
      return go_on;
    }, &report);
    if (!read.ok()) return read;
    if (!go_on) return Status::Ok();
    if (fed_this_round == 0) {
      return Status::InvalidArgument(log_dir_ + ": no record of the log fits this run (" +
                                        std::to_string(skipped_.load()) + " skipped)");
    }
    if (epoch == 1) records_per_epoch_ = fed_this_round;
  }
  return Status::Ok();
}

bool LogFeeder::Feed(msg::Sequence&& sequence) {
  while (!stop_) {
    const Status s = table_->Insert(std::move(sequence), 100ms);
    if (s.ok()) {
      ++fed_;
      return true;
    }
    if (s.code() != StatusCode::kTimeout) return false;  // closed
  }
  return false;
}

LogFeeder::Position LogFeeder::position() const {
  return {fed_.load(), epoch_.load(), records_per_epoch_.load(), skipped_.load()};
}

}  // namespace trackgym::replay
