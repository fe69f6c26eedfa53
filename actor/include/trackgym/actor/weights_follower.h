#pragma once
// WeightsFollower: which broadcast weights an actor takes up.
//
// Versions compare only within one learner incarnation (one learner
// process). A learner restarted from its last checkpoint publishes versions
// lower than the ones actors already hold, and those are newer all the
// same; within one incarnation only a higher version is. One thread; O(1).

#include <cstdint>

namespace trackgym::actor {

class WeightsFollower {
 public:
  // Whether weights (incarnation, version) should replace the ones applied.
  bool IsNewer(uint64_t incarnation, uint64_t version) const;

  // Records weights as applied. True when versions of the same learner were
  // skipped in between (the actor fell behind the broadcast).
  bool Applied(uint64_t incarnation, uint64_t version);

  uint64_t version() const { return version_; }  // 0 before any
  // Whether weights of `incarnation` come from another learner than the
  // ones applied (false before any).
  bool IsAnotherLearner(uint64_t incarnation) const { return any_ && incarnation != incarnation_; }

 private:
  bool any_ = false;
  uint64_t incarnation_ = 0;
  uint64_t version_ = 0;
};

}  // namespace trackgym::actor
