#include "trackgym/common/durable_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "trackgym/common/durable_file_writer.h"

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
  DurableFileWriter file(path);
  if (Status s = file.Append(bytes); !s.ok()) return s;
  return file.Finish();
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
