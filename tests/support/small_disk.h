#pragma once
// SmallDisk: a tmpfs of a given size mounted at a directory for as long as
// it lives, to test what a full disk does (root only: mounted() is false
// otherwise, and the test skips), which can be filled up and emptied again.
// Header-only.

#include <sys/mount.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace trackgym::testing {

class SmallDisk {
 public:
  SmallDisk(const std::string& path, const std::string& size) : path_(path) {
    std::filesystem::create_directories(path);
    mounted_ = ::mount("tmpfs", path.c_str(), "tmpfs", 0, ("size=" + size).c_str()) == 0;
  }
  ~SmallDisk() {
    if (mounted_) ::umount2(path_.c_str(), MNT_DETACH);
  }
  SmallDisk(const SmallDisk&) = delete;
  SmallDisk& operator=(const SmallDisk&) = delete;

  bool mounted() const { return mounted_; }
  // Takes all the space left with a file ("filler"), to the last page.
  void Fill() const {
    std::ofstream filler(path_ + "/filler", std::ios::binary | std::ios::app);
    const std::string chunk(4096, 'f');
    while (filler.write(chunk.data(), static_cast<std::streamsize>(chunk.size())).flush()) {
    }
  }
  // Gives back what Fill() took.
  void Unfill() const { std::filesystem::remove(path_ + "/filler"); }
  // Frees space (or takes it away) without unmounting.
  bool Resize(const std::string& size) {
    return ::mount("tmpfs", path_.c_str(), "tmpfs", MS_REMOUNT, ("size=" + size).c_str()) == 0;
  }

 private:
  std::string path_;
  bool mounted_ = false;
};

}  // namespace trackgym::testing
