#include "trackgym/actor/weights_follower.h"

namespace trackgym::actor {

bool WeightsFollower::IsNewer(uint64_t incarnation, uint64_t version) const {
  return !any_ || incarnation != incarnation_ || version > version_;
}

bool WeightsFollower::Applied(uint64_t incarnation, uint64_t version) {
  const bool skipped = any_ && incarnation == incarnation_ && version > version_ + 1;
  any_ = true;
  incarnation_ = incarnation;
  version_ = version;
  return skipped;
}

}  // namespace trackgym::actor
