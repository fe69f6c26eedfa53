#pragma once
// Structural validation of every TrackGym message a process receives.
//
// Each function returns "" for a valid message, else a short, stable reason
// ("bad schema version", "NaN reward", ...) used as a counter key and in
// logs. Cheap: sizes and finiteness only, plus a CRC over a weights blob;
// frames are not decoded (zstd frames are checked by their header).

#include <trackgym/msg/Experience.h>
#include <trackgym/msg/Lobby.h>
#include <trackgym/msg/Sampling.h>
#include <trackgym/msg/Telemetry.h>
#include <trackgym/msg/Weights.h>

#include <cstdint>
#include <string>

namespace trackgym {

struct SequenceLimits {
  uint32_t max_steps = 1024;
  uint32_t max_history_frames = 16;
  uint32_t max_frame_side = 4096;
  uint32_t max_channels = 4;
  uint32_t max_vector_dim = 1024;
  uint32_t max_lstm_size = 65536;
  uint32_t num_actions = 6;
};

struct BatchLimits {
  uint32_t max_batch_size = 4096;
  uint32_t max_credits = 64;
};

// What one run's model takes. A sequence valid in itself but made for
// another model (other frame sizes, stack depth, vector or LSTM size) would
// be stored and then make the learner drop every batch it is sampled into.
struct ModelContract {
  uint32_t height = 0;          // of every frame; 0: nothing is checked
  uint32_t width = 0;
  uint32_t history_frames = 0;  // frame_stack - 1
  bool rgb = true;              // rgb frames required
  uint32_t vector_dim = 0;
  uint32_t lstm_size = 0;       // LSTM state, when a sequence carries one
  uint32_t max_steps = 0;       // the learner's sequence length
  uint32_t num_actions = 0;
};

std::string ValidateFrame(const msg::Frame& frame, const SequenceLimits& limits);
std::string ValidateSequence(const msg::Sequence& sequence, const SequenceLimits& limits = {});
// "" when a (valid) sequence fits `contract`, else a short stable reason.
std::string CheckSequenceFitsModel(const msg::Sequence& sequence, const ModelContract& contract);
// Verifies the checksum and that every parameter is finite too. max_bytes
// bounds the blob (default 1 GiB).
std::string ValidateWeights(const msg::Weights& weights, uint64_t max_bytes = uint64_t{1} << 30);
std::string ValidateSampleRequest(const msg::SampleRequest& request, const BatchLimits& limits = {});
std::string ValidateSampleBatch(const msg::SampleBatch& batch, const SequenceLimits& limits = {},
                                const BatchLimits& batch_limits = {});
std::string ValidatePriorityUpdate(const msg::PriorityUpdate& update,
                                   const BatchLimits& limits = {});
std::string ValidateEpisodeResult(const msg::EpisodeResult& result);
std::string ValidateProcessStatus(const msg::ProcessStatus& status);
std::string ValidateCurriculum(const msg::Curriculum& curriculum);
// At most kMaxAcknowledgedActors actors, each once.
inline constexpr size_t kMaxAcknowledgedActors = 1024;
std::string ValidateExperienceAcks(const msg::ExperienceAcks& acks);
// The lobby of a served run (idl/Lobby.idl): a run id of the allowed
// characters, a config of at most 1 MB, at most 256 actors asked or granted.
std::string ValidateRunInvitation(const msg::RunInvitation& invitation);
std::string ValidateJoinRequest(const msg::JoinRequest& request);
std::string ValidateJoinGrant(const msg::JoinGrant& grant);

}  // namespace trackgym
