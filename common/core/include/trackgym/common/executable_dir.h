#pragma once
// Where the running executable is (from /proc/self/exe): installed files are
// found relative to it (bin/../share/trackgym). Empty when it cannot be read.

#include <filesystem>

namespace trackgym {

std::filesystem::path ExecutableDir();

}  // namespace trackgym
