#include "trackgym/common/durable_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace trackgym {
namespace {

namespace fs = std::filesystem;

Status Failed(const std::string& what, const std::string& path, int error) {
  return Status::Internal("cannot " + what + " " + path + ": " + std::strerror(error));
}

std::string Parent(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  return parent.empty() ? "." : parent.string();
}

}  // namespace

void SyncPath(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

Status WriteFileDurably(const std::string& path, std::string_view bytes) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return Failed("create", path, errno);
  int error = 0;
  for (size_t done = 0; done < bytes.size() && error == 0;) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n > 0) {
      done += static_cast<size_t>(n);
    } else if (n < 0 && errno != EINTR) {
      error = errno;
    }
  }
  if (error == 0 && ::fsync(fd) != 0) error = errno;
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error != 0) {
    ::unlink(path.c_str());
    return Failed("write", path, error);
  }
  return Status::Ok();
}

Status ReplaceFileAtomically(const std::string& path, std::string_view bytes) {
  const std::string tmp = path + ".tmp";
  if (Status s = WriteFileDurably(tmp, bytes); !s.ok()) return s;
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int error = errno;
    ::unlink(tmp.c_str());
    return Failed("rename into", path, error);
  }
  SyncPath(Parent(path));
  return Status::Ok();
}

Status PublishDirectory(const std::string& tmp, const std::string& final_dir) {
  std::error_code ec;
  SyncPath(tmp);
  fs::remove_all(final_dir, ec);
  fs::rename(tmp, final_dir, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove_all(tmp, ignored);
    return Status::Internal("cannot rename " + tmp + " into place as " + final_dir + ": " + ec.message());
  }
  SyncPath(Parent(final_dir));
  return Status::Ok();
}

}  // namespace trackgym
