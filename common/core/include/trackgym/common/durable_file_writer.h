#pragma once
// DurableFileWriter: a file written piece by piece with the guarantees of
// WriteFileDurably (durable_file.h) — every byte written with write(2) and
// checked, fsync'ed and closed by Finish() — for files too large to build
// in memory first (a replay checkpoint is gigabytes). Keeps the running
// size and CRC-32 of what was appended, so a caller can seal the file with
// a marker without reading it back.
//
// Not thread-safe: one thread appends and finishes. Append and Finish block
// on disk I/O. After the first failure every call returns that failure and
// the partial file is removed; a writer destroyed before Finish() removes
// its file too, so nothing half-written is left where a reader looks.

#include <cstdint>
#include <string>
#include <string_view>

#include "trackgym/common/status.h"

namespace trackgym {

class DurableFileWriter {
 public:
  // Creates (or truncates) `path`; a failure to do so is returned by the
  // first Append or by Finish.
  explicit DurableFileWriter(std::string path);
  ~DurableFileWriter();
  DurableFileWriter(const DurableFileWriter&) = delete;
  DurableFileWriter& operator=(const DurableFileWriter&) = delete;

  // Buffers `bytes`, writing the buffer out when it fills.
  Status Append(std::string_view bytes);
  // Writes what is buffered, fsyncs and closes the file. Once; no Append after.
  Status Finish();

  uint64_t size() const { return size_; }
  uint32_t crc32() const { return crc_; }

 private:
  Status WriteAll(std::string_view bytes);
  Status Fail(const std::string& what, int error);

  std::string path_;
  int fd_ = -1;
  Status failure_;
  std::string buffer_;
  uint64_t size_ = 0;
  uint32_t crc_ = 0;
  bool finished_ = false;
};

}  // namespace trackgym
