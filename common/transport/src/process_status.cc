#include "trackgym/common/process_status.h"

#include <unistd.h>

namespace trackgym {

std::string HostName() {
  char host[256] = {};
  ::gethostname(host, sizeof(host) - 1);
  return host;
}

msg::ProcessStatus MakeProcessStatus(const std::string& role, const std::string& instance, double uptime_s,
                                     const Counters& counters) {
  msg::ProcessStatus status;
  status.schema_version(msg::WIRE_SCHEMA_VERSION);
  status.role(role);
  status.instance(instance);
  status.host(HostName());
  status.pid(static_cast<uint32_t>(::getpid()));
  status.uptime_s(uptime_s);
  for (const auto& [name, value] : counters) {
    msg::Counter c;
    c.name(name);
    c.value(value);
    status.counters().push_back(std::move(c));
  }
  return status;
}

double CounterValue(const msg::ProcessStatus& status, const std::string& name, double fallback) {
  for (const auto& c : status.counters()) {
    if (c.name() == name) return c.value();
  }
  return fallback;
}

}  // namespace trackgym
