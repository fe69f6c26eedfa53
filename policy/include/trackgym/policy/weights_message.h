#pragma once
// WeightsBlob ↔ msg::Weights, the broadcast form of a network's weights.
// Thread-safe; O(bytes).

#include <trackgym/msg/Weights.h>

#include <cstdint>

#include "trackgym/policy/weights_blob.h"

namespace trackgym::policy {

// Stamps the message with `version`, `learner_step` and the system clock.
msg::Weights ToWeightsMessage(WeightsBlob&& blob, uint64_t version, uint64_t learner_step);
WeightsBlob FromWeightsMessage(msg::Weights&& message);

// Nanoseconds since the Unix epoch on the system clock (as in publish_time_ns).
uint64_t SystemTimeNs();

}  // namespace trackgym::policy
