#pragma once
// Deterministic TrackGym messages for transport tests: the same (seed, index)
// always gives the same content, so a receiving process can rebuild what the
// sender sent and compare bit for bit.

#include <trackgym/msg/Experience.h>
#include <trackgym/msg/Sampling.h>
#include <trackgym/msg/Telemetry.h>
#include <trackgym/msg/Weights.h>

#include <cstdint>
#include <string>

#include "trackgym/common/cdr_codec.h"
#include "trackgym/common/message_validation.h"
#include <vector>

namespace trackgym::testing {

struct SequenceShape {
  uint32_t num_steps = 8;
  uint32_t history_frames = 3;
  uint16_t height = 12;
  uint16_t width = 16;
  bool rgb = true;
  bool zstd = true;  // compress frames (else raw, incompressible payload)
};

msg::Sequence MakeSequence(uint64_t seed, uint64_t index, const SequenceShape& shape = {});
// The model a default-shaped sequence fits (tests/data/sample_model.yaml too).
ModelContract SampleModelContract();
msg::Weights MakeWeights(uint64_t seed, uint64_t version, size_t num_floats);
msg::SampleRequest MakeSampleRequest(uint64_t seed, uint64_t index);
msg::SampleBatch MakeSampleBatch(uint64_t seed, uint64_t index, uint32_t batch_size = 4);
msg::PriorityUpdate MakePriorityUpdate(uint64_t seed, uint64_t index, uint32_t count = 32);
msg::EpisodeResult MakeEpisodeResult(uint64_t seed, uint64_t index);
msg::ProcessStatus MakeProcessStatus(uint64_t seed, uint64_t index);
msg::Curriculum MakeCurriculum(uint64_t seed, uint64_t index);
msg::ExperienceAcks MakeExperienceAcks(uint64_t seed, uint64_t index);
msg::RunInvitation MakeRunInvitation(uint64_t seed, uint64_t index);
msg::JoinRequest MakeJoinRequest(uint64_t seed, uint64_t index);
msg::JoinGrant MakeJoinGrant(uint64_t seed, uint64_t index);

// Serialized CDR bytes of a message (what goes on the wire).
template <typename Message>
std::vector<uint8_t> SerializeToBytes(const Message& message) {
  return SerializeMessage(message);
}

}  // namespace trackgym::testing
