#include "trackgym/common/durable_file_writer.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "trackgym/common/check.h"
#include "trackgym/common/checksum.h"

namespace trackgym {
namespace {

// Large enough that write(2) calls cost nothing next to the copying; small
// enough to stay in cache.
constexpr size_t kBufferBytes = 4 << 20;

}  // namespace

DurableFileWriter::DurableFileWriter(std::string path) : path_(std::move(path)) {
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) failure_ = Status::Internal("cannot create " + path_ + ": " + std::strerror(errno));
}

DurableFileWriter::~DurableFileWriter() {
  if (fd_ < 0) return;  // finished, or failed and already removed
  ::close(fd_);
  ::unlink(path_.c_str());
}

Status DurableFileWriter::Append(std::string_view bytes) {
  if (!failure_.ok()) return failure_;
  TRACKGYM_CHECK(!finished_, "Append() after Finish() on " + path_);
  crc_ = Crc32(bytes.data(), bytes.size(), crc_);
  size_ += bytes.size();
  if (buffer_.size() + bytes.size() > kBufferBytes) {
    if (Status s = WriteAll(buffer_); !s.ok()) return s;
    buffer_.clear();
  }
  if (bytes.size() >= kBufferBytes) return WriteAll(bytes);
  buffer_.append(bytes);
  return Status::Ok();
}

Status DurableFileWriter::Finish() {
  if (!failure_.ok()) return failure_;
  TRACKGYM_CHECK(!finished_, "Finish() called twice on " + path_);
  if (Status s = WriteAll(buffer_); !s.ok()) return s;
  buffer_.clear();
  if (::fsync(fd_) != 0) return Fail("write", errno);
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) return Fail("write", errno);
  finished_ = true;
  return Status::Ok();
}

Status DurableFileWriter::WriteAll(std::string_view bytes) {
  for (size_t done = 0; done < bytes.size();) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n > 0) {
      done += static_cast<size_t>(n);
    } else if (n < 0 && errno != EINTR) {
      return Fail("write", errno);
    }
  }
  return Status::Ok();
}

Status DurableFileWriter::Fail(const std::string& what, int error) {
  failure_ = Status::Internal("cannot " + what + " " + path_ + ": " + std::strerror(error));
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  ::unlink(path_.c_str());
  return failure_;
}

}  // namespace trackgym
