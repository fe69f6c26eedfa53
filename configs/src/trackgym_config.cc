#include "trackgym/config/trackgym_config.h"

#include "trackgym/common/config_error.h"

namespace trackgym {

void TrackGymConfig::Validate() const {
  ValidateSection("transport", transport);
  ValidateSection("logging", logging);
  ValidateSection("env", env);
}

}  // namespace trackgym
