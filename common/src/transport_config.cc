#include "trackgym/common/transport_config.h"

#include <string>

#include "trackgym/common/config_error.h"
#include "trackgym/common/host_port.h"

namespace trackgym {

void TransportConfig::Validate() const {
  ConfigCheck(domain_id >= 0 && domain_id <= 232, "domain_id", std::to_string(domain_id),
              "must be in [0, 232] (Fast DDS port mapping)");
  if (!discovery_server.empty()) {
    ConfigCheck(ParseHostPort(discovery_server).has_value(), "discovery_server", discovery_server,
                "must be host:port with an IPv4 address or host name and a port in 1..65535");
  }
  for (size_t i = 0; i < initial_peers.size(); ++i) {
    ConfigCheck(!initial_peers[i].empty(), "initial_peers[" + std::to_string(i) + "]", "",
                "must be a host name or IPv4 address");
  }
  ConfigCheck(shm_segment_mb >= 1 && shm_segment_mb <= 1024, "shm_segment_mb",
              std::to_string(shm_segment_mb), "must be in [1, 1024]");
  ConfigCheck(udp_buffer_kb >= 64 && udp_buffer_kb <= 1 << 20, "udp_buffer_kb",
              std::to_string(udp_buffer_kb), "must be in [64, 1048576]");
  ConfigCheck(write_timeout_s > 0 && write_timeout_s <= 3600, "write_timeout_s",
              std::to_string(write_timeout_s), "must be in (0, 3600]");
}

}  // namespace trackgym
