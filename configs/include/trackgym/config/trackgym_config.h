#pragma once
// TrackGymConfig: the whole configuration of a TrackGym run, one YAML file
// (configs/*.yaml). Each process reads the sections it needs.

#include "trackgym/common/logging_config.h"
#include "trackgym/common/transport_config.h"
#include "trackgym/sim/env_config.h"

namespace trackgym {

struct TrackGymConfig {
  TransportConfig transport;
  LoggingConfig logging;
  sim::EnvConfig env;

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("transport", &transport);
    a->Visit("logging", &logging);
    a->Visit("env", &env);
  }
  void Validate() const;
};

}  // namespace trackgym
