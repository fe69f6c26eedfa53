#pragma once
// Whether the kernel grants the UDP socket buffers TrackGym asks for
// (transport.udp_buffer_kb): without them, large samples (experience,
// weights) between hosts are dropped by the kernel and resent until the
// link seems dead. Checked by hosts of a multi-machine run. Any thread.

#include <string>

namespace trackgym::launcher {

// Empty when net.core.rmem_max and wmem_max (read from `sysctl_dir`) allow
// `udp_buffer_kb`; else a warning naming the setting, its value and the
// command that fixes it.
std::string SocketBufferWarning(int udp_buffer_kb, const std::string& sysctl_dir = "/proc/sys/net/core");

}  // namespace trackgym::launcher
