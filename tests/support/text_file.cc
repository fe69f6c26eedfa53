#include "text_file.h"

#include <fstream>
#include <sstream>

namespace trackgym::testing {

std::string ReadTextFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace trackgym::testing
