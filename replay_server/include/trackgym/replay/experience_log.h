#pragma once
// The experience log: every inserted sequence appended to segmented files,
// one record each — [magic "TGXR" | payload length | CRC-32 of payload |
// payload = the sequence's CDR bytes] — so that a stream can be replayed
// offline (preloading a table, or `trackgym-play` re-publishing it).
//
// A torn or corrupt record (a crash mid-write, a bad disk) is detected by
// its marker, length and CRC, reported and skipped: the reader resumes at
// the next record marker, so every intact record before and after it is
// read, whichever header field or payload byte was damaged.
// Writer and reader are each for one thread.

#include <trackgym/msg/Experience.h>

#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "trackgym/common/status.h"

namespace trackgym::replay {

class ExperienceLogWriter {
 public:
  // Appends to a new segment in `dir` (created if needed), after any
  // existing ones; a segment is closed once it exceeds `segment_bytes`.
  // Throws std::runtime_error when `dir` cannot be written.
  ExperienceLogWriter(const std::string& dir, uint64_t segment_bytes);
  ~ExperienceLogWriter();
  ExperienceLogWriter(const ExperienceLogWriter&) = delete;
  ExperienceLogWriter& operator=(const ExperienceLogWriter&) = delete;

  // The record is handed to the OS before this returns (it survives a kill
  // of the process; fsync on Flush or segment change).
  Status Append(const msg::Sequence& sequence);
  Status Flush();
  // Closes the current segment (flushed and fsynced) and opens the next,
  // whose number it stores in `*number`: every record appended from now on
  // is in that segment or a later one.
  Status StartNewSegment(uint64_t* number);
  uint64_t records() const { return records_; }

 private:
  Status OpenNextSegment();

  std::string dir_;
  uint64_t segment_bytes_;
  std::FILE* file_ = nullptr;
  uint64_t segment_size_ = 0;
  uint64_t next_segment_ = 1;
  uint64_t records_ = 0;
};

struct LogReadReport {
  uint64_t records = 0;    // good records delivered
  uint64_t corrupt = 0;    // damaged stretches skipped (bad marker, length, CRC or payload) with a record after
  uint64_t torn = 0;       // segments ending in an incomplete record (no record after it)
  uint64_t skipped_bytes = 0;
  std::vector<std::string> problems;  // one line each: segment, offset, what
};

// Calls `on_record` for every good record of every segment in `dir` numbered
// `first_segment` or later, in order; stops early when it returns false.
// Missing dir: kNotFound.
Status ReadExperienceLog(const std::string& dir, const std::function<bool(msg::Sequence&&)>& on_record,
                         LogReadReport* report, uint64_t first_segment = 0);

// The segment files of `dir`, in order.
std::vector<std::string> LogSegments(const std::string& dir);

// The number of a segment file ("segment-000042.log" → 42).
uint64_t SegmentNumber(const std::string& path);

// Deletes the segments of `dir` numbered below `first_kept`; returns how many.
int RemoveSegmentsBefore(const std::string& dir, uint64_t first_kept);

}  // namespace trackgym::replay
