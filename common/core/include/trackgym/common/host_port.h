#pragma once
// "host:port" parsing for discovery servers and peers.

#include <cstdint>
#include <optional>
#include <string>

namespace trackgym {

struct HostPort {
  std::string host;
  uint16_t port = 0;
};

// nullopt unless `text` is "host:port" with a non-empty host and port 1..65535.
std::optional<HostPort> ParseHostPort(const std::string& text);

// Resolves a host name or dotted IPv4 address to dotted IPv4; nullopt if unknown.
std::optional<std::string> ResolveIpv4(const std::string& host);

}  // namespace trackgym
