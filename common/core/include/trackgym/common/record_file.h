#pragma once
// RecordFile: an append-only file of newline-terminated records (a run's
// metrics.jsonl, episodes.csv) that a full disk can neither tear nor stop.
//
// Append() only queues; Flush() writes the queue in order, each record whole
// or not at all (a write that fits in part is cut back off the file). What
// does not fit waits in memory, up to `max_pending_bytes` (then the oldest
// records are dropped and counted), and goes out with a later Flush() once
// there is space again. A file whose last record was torn by a killed
// writer gets a newline first, so that the next record starts on a line of
// its own.
//
// Blocking (disk I/O) in Flush() and the destructor. Not thread-safe: one
// thread owns it.

#include <cstdint>
#include <deque>
#include <string>

#include "trackgym/common/status.h"

namespace trackgym {

class RecordFile {
 public:
  // Opens (or creates) `path` for appending. Throws std::runtime_error
  // naming the path and the reason when it cannot.
  explicit RecordFile(std::string path, size_t max_pending_bytes = size_t{16} << 20);
  ~RecordFile();  // a last Flush(); what still does not fit is lost
  RecordFile(const RecordFile&) = delete;
  RecordFile& operator=(const RecordFile&) = delete;

  // Queues one record; a missing final newline is added.
  void Append(std::string record);
  // Writes every queued record it can, in order. kInternal naming the path
  // and the system's reason when some are still queued.
  Status Flush();

  const std::string& path() const { return path_; }
  size_t pending_records() const { return pending_.size(); }
  uint64_t dropped_records() const { return dropped_records_; }

 private:
  // Writes `record` whole at the end of the file, or leaves the file as it was.
  Status WriteWhole(const std::string& record);

  std::string path_;
  size_t max_pending_bytes_;
  int fd_ = -1;
  std::deque<std::string> pending_;
  size_t pending_bytes_ = 0;
  uint64_t dropped_records_ = 0;
};

}  // namespace trackgym
