#pragma once
// LogFeeder: an experience log fed into a table the way live actors feed it:
// record after record, each insert waiting while the table's rate limiter
// holds inserts back — so the learner goes through the log at
// samples_per_insert and never waits for actors that are not there — and
// the whole log again and again (`epochs` rounds; 0: until stopped).
// Records that are invalid or not for the run's model are counted and
// skipped. Memory: one log segment at a time.
//
// Run() blocks the calling thread until the rounds are done, Stop() is
// called or the table is closed; Stop() and position() from any thread.

#include <atomic>
#include <cstdint>
#include <string>

#include "trackgym/common/message_validation.h"
#include "trackgym/common/status.h"
#include "trackgym/replay/table.h"

namespace trackgym::replay {

class LogFeeder {
 public:
  LogFeeder(std::string log_dir, int epochs, Table* table, ModelContract model);

  // kOk when done or stopped; kNotFound without a log; kInvalidArgument
  // when a round found no record to insert.
  Status Run();
  void Stop() { stop_ = true; }

  struct Position {
    uint64_t fed = 0;                // records inserted, all rounds
    uint64_t epoch = 0;              // the round under way, from 1
    uint64_t records_per_epoch = 0;  // valid records of one round; 0 until the first round ends
    uint64_t skipped = 0;            // invalid or not for the model, all rounds
  };
  Position position() const;

 private:
  // Inserts `sequence`, waiting on the rate limiter; false once stopped or closed.
  bool Feed(msg::Sequence&& sequence);

  std::string log_dir_;
  int epochs_;
  Table* table_;
  ModelContract model_;
  std::atomic<bool> stop_{false};
  std::atomic<uint64_t> fed_{0}, epoch_{0}, records_per_epoch_{0}, skipped_{0};
};

}  // namespace trackgym::replay
