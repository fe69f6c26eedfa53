#pragma once
// TransportConfig: how a process joins the TrackGym DDS domain.

#include <string>
#include <vector>

namespace trackgym {

struct SecurityConfig {
  // A directory made by `trackgym certs init` (common/security_files.h):
  // every participant authenticates with its role's identity from there,
  // every topic is encrypted and access-controlled. Empty: plain DDS.
  std::string dir;

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("dir", &dir);
  }
};

struct TransportConfig {
  // DDS domain; processes only see each other within one domain. 0..232.
  int domain_id = 0;
  // Fast DDS XML profiles with the QoS of every TrackGym topic. Empty: the
  // installed deploy/dds/trackgym_profiles.xml (or $TRACKGYM_DDS_PROFILES).
  std::string profiles_file;
  // "host:port" of a Fast DDS discovery server (`fastdds discovery`). Empty:
  // $ROS_DISCOVERY_SERVER if set, else multicast discovery on the LAN.
  std::string discovery_server;
  // Unicast addresses to contact directly where multicast does not reach.
  std::vector<std::string> initial_peers;
  // Shared-memory transport between processes on one host (else UDP
  // loopback, as fast for TrackGym's streams: docs/transport.md). Off by
  // default: Fast DDS 2.9.1 (Debian's) keeps writing into a dead reader's
  // port segment after that reader's process was restarted on the same
  // port, so a restarted replay server never heard from the actors again
  // (fixed upstream in 2.9.2). The 512 KB segment default of Fast DDS is too
  // small for experience samples: 32 MB.
  bool shared_memory = false;
  int shm_segment_mb = 32;
  // UDP socket buffers; large samples across hosts need 4 MB or UDP drops.
  int udp_buffer_kb = 4096;
  // How long a write may wait for reader space (back-pressure) in total.
  double write_timeout_s = 10.0;
  // The run this process belongs to. Its writers and readers match only
  // those of the same run (DDS partition "trackgym.run.<run_id>"), so runs
  // sharing a domain never see each other's traffic. `trackgym train` sets
  // a fresh one per run and --resume keeps it. Empty: the default
  // partition (tools and tests outside any run). Letters, digits, '-', '_'.
  std::string run_id;
  SecurityConfig security;

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("domain_id", &domain_id);
    a->Visit("profiles_file", &profiles_file);
    a->Visit("discovery_server", &discovery_server);
    a->Visit("initial_peers", &initial_peers);
    a->Visit("shared_memory", &shared_memory);
    a->Visit("shm_segment_mb", &shm_segment_mb);
    a->Visit("udp_buffer_kb", &udp_buffer_kb);
    a->Visit("write_timeout_s", &write_timeout_s);
    a->Visit("run_id", &run_id);
    a->Visit("security", &security);
  }
  void Validate() const;
};

// The DDS partition of a run's traffic: "" for an empty run id.
std::string RunPartition(const std::string& run_id);

// The transport of a served run's lobby (idl/Lobby.idl): `transport` in the
// default partition (a joining host knows no run id yet), over UDP.
TransportConfig LobbyTransport(TransportConfig transport);

// A new run id: 16 random hex digits.
std::string NewRunId();

}  // namespace trackgym
