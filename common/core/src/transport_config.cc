#include "trackgym/common/transport_config.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <random>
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
  // Partition names are patterns in DDS: '*' or '?' would match other runs.
  const bool plain = std::all_of(run_id.begin(), run_id.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_';
  });
  ConfigCheck(plain && run_id.size() <= 64, "run_id", run_id,
              "must be at most 64 letters, digits, '-' or '_'");
}

TransportConfig LobbyTransport(TransportConfig transport) {
  transport.run_id.clear();
  transport.shared_memory = false;
  return transport;
}

std::string RunPartition(const std::string& run_id) {
  return run_id.empty() ? std::string() : "trackgym.run." + run_id;
}

std::string NewRunId() {
  std::random_device device;
  const uint64_t value = (uint64_t{device()} << 32) | device();
  char text[17];
  std::snprintf(text, sizeof(text), "%016llx", static_cast<unsigned long long>(value));
  return text;
}

}  // namespace trackgym
