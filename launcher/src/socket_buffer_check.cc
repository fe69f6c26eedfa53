#include "trackgym/launcher/socket_buffer_check.h"

#include <fstream>

namespace trackgym::launcher {

std::string SocketBufferWarning(int udp_buffer_kb, const std::string& sysctl_dir) {
  const long long wanted = static_cast<long long>(udp_buffer_kb) * 1024;
  std::string short_of;
  for (const char* name : {"rmem_max", "wmem_max"}) {
    std::ifstream in(sysctl_dir + "/" + name);
    long long value = 0;
    if (!(in >> value)) {
      short_of += std::string(short_of.empty() ? "" : ", ") + "net.core." + name + " unreadable";
    } else if (value < wanted) {
      short_of += std::string(short_of.empty() ? "" : ", ") + "net.core." + name + " is " + std::to_string(value);
    }
  }
  if (short_of.empty()) return "";
  return short_of + " (bytes), below the " + std::to_string(wanted) +
         " that transport.udp_buffer_kb asks for: large samples between hosts will be dropped and resent. Fix: "
         "sudo deploy/tune-network.sh (sysctl -w net.core.rmem_max=" + std::to_string(wanted) +
         " net.core.wmem_max=" + std::to_string(wanted) + ")";
}

}  // namespace trackgym::launcher
