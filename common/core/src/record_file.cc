#include "trackgym/common/record_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <utility>

namespace trackgym {
namespace {

std::string Reason(int error) { return std::strerror(error); }

}  // namespace

RecordFile::RecordFile(std::string path, size_t max_pending_bytes)
    : path_(std::move(path)), max_pending_bytes_(max_pending_bytes) {
  fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error("cannot open " + path_ + ": " + Reason(errno));
  struct stat st{};
  char last = '\n';
  if (::fstat(fd_, &st) == 0 && st.st_size > 0 && ::pread(fd_, &last, 1, st.st_size - 1) == 1 && last != '\n') {
    pending_.push_back("\n");  // ends the torn record
    pending_bytes_ = 1;
  }
}

RecordFile::~RecordFile() {
  (void)Flush();
  ::close(fd_);
}

void RecordFile::Append(std::string record) {
  if (record.empty() || record.back() != '\n') record.push_back('\n');
  pending_bytes_ += record.size();
  pending_.push_back(std::move(record));
  while (pending_bytes_ > max_pending_bytes_ && pending_.size() > 1) {
    pending_bytes_ -= pending_.front().size();
    pending_.pop_front();
    ++dropped_records_;
  }
}

Status RecordFile::Flush() {
  while (!pending_.empty()) {
    if (Status s = WriteWhole(pending_.front()); !s.ok()) return s;
    pending_bytes_ -= pending_.front().size();
    pending_.pop_front();
  }
  return Status::Ok();
}

Status RecordFile::WriteWhole(const std::string& record) {
  struct stat st{};
  if (::fstat(fd_, &st) != 0) return Status::Internal(path_ + ": " + Reason(errno));
  size_t written = 0;
  while (written < record.size()) {
    const ssize_t n = ::write(fd_, record.data() + written, record.size() - written);
    if (n > 0) {
      written += static_cast<size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    const int error = n < 0 ? errno : ENOSPC;
    // The part that fitted would be a torn record for every reader.
    if (written > 0 && ::ftruncate(fd_, st.st_size) != 0) {
      return Status::Internal(path_ + ": cannot cut back a partly written record: " + Reason(errno));
    }
    return Status::Internal("cannot append to " + path_ + ": " + Reason(error) + " (" +
                            std::to_string(pending_.size()) + " records wait)");
  }
  return Status::Ok();
}

}  // namespace trackgym
