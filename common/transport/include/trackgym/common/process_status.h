#pragma once
// The heartbeat every TrackGym process publishes on topics::kStatus, and
// reading a counter back out of one. Thread-safe; O(counters).

#include <trackgym/msg/Telemetry.h>

#include <string>
#include <utility>
#include <vector>

namespace trackgym {

using Counters = std::vector<std::pair<std::string, double>>;

// role "actor" / "learner" / "replay"; instance unique per process; host and
// pid filled in from this process.
msg::ProcessStatus MakeProcessStatus(const std::string& role, const std::string& instance, double uptime_s,
                                     const Counters& counters);

// This host's name (gethostname), as heartbeats carry it.
std::string HostName();

// The counter's value, or `fallback` when the status has none of that name.
double CounterValue(const msg::ProcessStatus& status, const std::string& name, double fallback = 0);

}  // namespace trackgym
