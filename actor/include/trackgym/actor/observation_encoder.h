#pragma once
// ObservationEncoder: an environment observation in the form actors send and
// the network reads (see trackgym/policy/observation_tensors.h): depth
// quantized to uint16 over [0, max_depth], RGB as is, the vector as
// measured. Stateless apart from its config; thread-safe; O(pixels).

#include <trackgym/msg/Experience.h>

#include <cstdint>
#include <vector>

#include "trackgym/sim/drone_env.h"

namespace trackgym::actor {

struct EncodedObservation {
  int height = 0;
  int width = 0;
  std::vector<uint16_t> depth;  // H × W
  std::vector<uint8_t> rgb;     // H × W × 3; empty when RGB is not used
  std::vector<float> vector;
  msg::Frame depth_frame;       // the same, encoded for the wire
  msg::Frame rgb_frame;
};

class ObservationEncoder {
 public:
  ObservationEncoder(double max_depth, bool use_rgb, int zstd_level);
  // Quantized and encoded for the wire.
  EncodedObservation Encode(const sim::Observation& observation) const;
  // Quantized only (depth_frame and rgb_frame empty): what acting needs
  // when nothing is sent, e.g. evaluation.
  EncodedObservation Quantize(const sim::Observation& observation) const;

 private:
  double max_depth_;
  bool use_rgb_;
  int zstd_level_;
};

}  // namespace trackgym::actor
