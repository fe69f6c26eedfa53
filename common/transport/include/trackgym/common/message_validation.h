#pragma once
// Structural validation of every TrackGym message a process receives.
//
// Each function returns Ok for a valid message, else kInvalidArgument whose
// message is a short, stable reason ("bad schema version", "NaN reward", ...)
// used as a counter key and in logs. Cheap: sizes and finiteness only, plus a CRC over a weights blob;
// frames are not decoded (zstd frames are checked by their header).

#include <trackgym/msg/Experience.h>
#include <trackgym/msg/Lobby.h>
#include <trackgym/msg/Sampling.h>
#include <trackgym/msg/Telemetry.h>
#include <trackgym/msg/Weights.h>

#include <cstdint>
#include <string>

#include "trackgym/common/status.h"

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

Status ValidateFrame(const msg::Frame& frame, const SequenceLimits& limits);
Status ValidateSequence(const msg::Sequence& sequence, const SequenceLimits& limits = {});
// Ok when a (valid) sequence fits `contract`, else a short stable reason.
Status CheckSequenceFitsModel(const msg::Sequence& sequence, const ModelContract& contract);
// What a replay server admits, from actors or from a log: ValidateSequence,
// then CheckSequenceFitsModel.
Status ValidateSequenceForModel(const msg::Sequence& sequence, const ModelContract& contract);
// Verifies the checksum and that every parameter is finite too. max_bytes
// bounds the blob (default 1 GiB).
Status ValidateWeights(const msg::Weights& weights, uint64_t max_bytes = uint64_t{1} << 30);
Status ValidateSampleRequest(const msg::SampleRequest& request, const BatchLimits& limits = {});
Status ValidateSampleBatch(const msg::SampleBatch& batch, const SequenceLimits& limits = {},
                           const BatchLimits& batch_limits = {});
Status ValidatePriorityUpdate(const msg::PriorityUpdate& update, const BatchLimits& limits = {});
Status ValidateEpisodeResult(const msg::EpisodeResult& result);
Status ValidateProcessStatus(const msg::ProcessStatus& status);
Status ValidateCurriculum(const msg::Curriculum& curriculum);
// At most kMaxAcknowledgedActors actors, each once.
inline constexpr size_t kMaxAcknowledgedActors = 1024;
Status ValidateExperienceAcks(const msg::ExperienceAcks& acks);
// The lobby of a served run (idl/Lobby.idl): a run id of the allowed
// characters, a config of at most 1 MB, at most 256 actors asked or granted.
Status ValidateRunInvitation(const msg::RunInvitation& invitation);
Status ValidateJoinRequest(const msg::JoinRequest& request);
Status ValidateJoinGrant(const msg::JoinGrant& grant);

}  // namespace trackgym
