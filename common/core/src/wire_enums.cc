#include "trackgym/common/wire_enums.h"

namespace trackgym {

const char* TerminationName(Termination termination) {
  switch (termination) {
    case Termination::kNone: return "none";
    case Termination::kIntercepted: return "intercepted";
    case Termination::kCollision: return "collision";
    case Termination::kGeofence: return "geofence";
    case Termination::kReturnCutoff: return "return_cutoff";
    case Termination::kTimeLimit: return "time_limit";
  }
  return "unknown";
}

}  // namespace trackgym
