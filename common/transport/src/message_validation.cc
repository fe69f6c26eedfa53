#include "trackgym/common/message_validation.h"

#include <trackgym/msg/Common.h>
#include <zstd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>

#include "trackgym/common/checksum.h"
#include "trackgym/common/wire_enums.h"

namespace trackgym {

namespace {

constexpr const char* kBadSchema = "bad schema version";

// Every rejection is kInvalidArgument; its message is the stable reason.
Status Invalid(std::string reason) { return Status::InvalidArgument(std::move(reason)); }

template <typename Container>
bool AllFinite(const Container& values) {
  return std::all_of(values.begin(), values.end(), [](auto v) { return std::isfinite(v); });
}

// A float is NaN or infinite when all its exponent bits are set.
bool AllFiniteFloats(const std::vector<uint8_t>& blob) {
  for (size_t i = 0; i + 4 <= blob.size(); i += 4) {
    uint32_t bits;
    std::memcpy(&bits, blob.data() + i, 4);
    if ((bits & 0x7F800000u) == 0x7F800000u) return false;
  }
  return true;
}

bool AllFiniteHalves(const std::vector<uint8_t>& blob) {
  for (size_t i = 0; i + 2 <= blob.size(); i += 2) {
    uint16_t bits;
    std::memcpy(&bits, blob.data() + i, 2);
    if ((bits & 0x7C00u) == 0x7C00u) return false;
  }
  return true;
}

bool SameShape(const msg::Frame& a, const msg::Frame& b) {
  return a.dtype() == b.dtype() && a.height() == b.height() && a.width() == b.width() &&
         a.channels() == b.channels();
}

// All frames valid and of one shape; `expected` frames (or 0 when allowed).
Status ValidateFrameStream(const std::vector<msg::Frame>& frames, size_t expected,
                                bool may_be_empty, const char* name,
                                const SequenceLimits& limits) {
  if (frames.empty() && may_be_empty) return Status::Ok();
  if (frames.size() != expected) return Invalid(std::string("wrong number of ") + name);
  for (const auto& frame : frames) {
    if (Status s = ValidateFrame(frame, limits); !s.ok()) return s;
    if (!SameShape(frame, frames.front())) return Invalid(std::string("inconsistent ") + name + " shape");
  }
  return Status::Ok();
}

}  // namespace

Status ValidateFrame(const msg::Frame& frame, const SequenceLimits& limits) {
  if (frame.codec() > kMaxFrameCodec) return Invalid("unknown frame codec");
  const size_t element = FrameDtypeSize(frame.dtype());
  if (element == 0) return Invalid("unknown frame dtype");
  if (frame.height() == 0 || frame.width() == 0 || frame.channels() == 0 ||
      frame.height() > limits.max_frame_side || frame.width() > limits.max_frame_side ||
      frame.channels() > limits.max_channels) {
    return Invalid("bad frame shape");
  }
  const size_t raw = size_t{frame.height()} * frame.width() * frame.channels() * element;
  if (frame.raw_size() != raw) return Invalid("frame raw_size does not match shape");
  if (static_cast<FrameCodec>(frame.codec()) == FrameCodec::kRaw) {
    if (frame.data().size() != raw) return Invalid("raw frame length does not match shape");
  } else {
    const auto content =
        ZSTD_getFrameContentSize(frame.data().data(), frame.data().size());
    if (content == ZSTD_CONTENTSIZE_ERROR || content == ZSTD_CONTENTSIZE_UNKNOWN) {
      return Invalid("corrupt zstd frame");
    }
    if (content != raw) return Invalid("zstd frame size does not match shape");
  }
  return Status::Ok();
}

Status ValidateSequence(const msg::Sequence& s, const SequenceLimits& limits) {
  if (s.schema_version() != msg::WIRE_SCHEMA_VERSION) return Invalid(kBadSchema);
  const size_t steps = s.num_steps();
  if (steps == 0 || steps > limits.max_steps) return Invalid("bad num_steps");
  if (s.history_frames() > limits.max_history_frames) return Invalid("bad history_frames");
  if (s.lstm_h().size() != s.lstm_c().size() || s.lstm_h().size() > limits.max_lstm_size) {
    return Invalid("bad lstm state size");
  }
  if (!AllFinite(s.lstm_h()) || !AllFinite(s.lstm_c())) return Invalid("non-finite lstm state");
  const size_t frames = s.history_frames() + steps + 1;
  if (Status r = ValidateFrameStream(s.depth_frames(), frames, false, "depth frames", limits); !r.ok()) return r;
  if (Status r = ValidateFrameStream(s.rgb_frames(), frames, true, "rgb frames", limits); !r.ok()) return r;
  if (s.vector_dim() > limits.max_vector_dim) return Invalid("bad vector_dim");
  if (s.vector_obs().size() != (steps + 1) * s.vector_dim()) return Invalid("wrong vector_obs length");
  if (!AllFinite(s.vector_obs())) return Invalid("non-finite vector observation");
  if (s.actions().size() != steps) return Invalid("wrong actions length");
  if (s.rewards().size() != steps) return Invalid("wrong rewards length");
  if (s.discounts().size() != steps) return Invalid("wrong discounts length");
  if (s.step_end().size() != steps) return Invalid("wrong step_end length");
  for (auto a : s.actions()) {
    if (a >= limits.num_actions) return Invalid("action out of range");
  }
  if (!AllFinite(s.rewards())) return Invalid("NaN or infinite reward");
  for (auto d : s.discounts()) {
    if (!(d >= 0.0f && d <= 1.0f)) return Invalid("discount outside [0, 1]");
  }
  for (auto e : s.step_end()) {
    if (e > kMaxStepEnd) return Invalid("unknown step_end value");
  }
  if (!std::isfinite(s.initial_priority()) || s.initial_priority() < 0) {
    return Invalid("bad initial priority");
  }
  return Status::Ok();
}

Status CheckSequenceFitsModel(const msg::Sequence& s, const ModelContract& c) {
  if (c.height == 0) return Status::Ok();
  const auto fits = [&](const msg::Frame& f) { return f.height() == c.height && f.width() == c.width; };
  if (!std::all_of(s.depth_frames().begin(), s.depth_frames().end(), fits) ||
      !std::all_of(s.rgb_frames().begin(), s.rgb_frames().end(), fits)) {
    return Invalid("frame size not the model's");
  }
  if (c.rgb && s.rgb_frames().empty()) return Invalid("no rgb frames for an rgb model");
  if (s.history_frames() != c.history_frames) return Invalid("history frames not the model's frame stack");
  if (s.vector_dim() != c.vector_dim) return Invalid("vector_dim not the model's");
  if (!s.lstm_h().empty() && s.lstm_h().size() != c.lstm_size) return Invalid("LSTM state size not the model's");
  if (s.num_steps() > c.max_steps) return Invalid("more steps than the learner's sequence length");
  for (auto a : s.actions()) {
    if (a >= c.num_actions) return Invalid("action beyond the model's actions");
  }
  return Status::Ok();
}

Status ValidateSequenceForModel(const msg::Sequence& sequence, const ModelContract& contract) {
  if (Status valid = ValidateSequence(sequence); !valid.ok()) return valid;
  return CheckSequenceFitsModel(sequence, contract);
}

Status ValidateWeights(const msg::Weights& w, uint64_t max_bytes) {
  if (w.schema_version() != msg::WIRE_SCHEMA_VERSION) return Invalid(kBadSchema);
  if (w.dtype() > kMaxBlobDtype) return Invalid("unknown blob dtype");
  if (w.blob().size() > max_bytes) return Invalid("weights blob too large");
  const bool half = static_cast<BlobDtype>(w.dtype()) == BlobDtype::kFloat16;
  const size_t element = half ? 2 : 4;
  // Divided, not multiplied: a count whose product wraps around must not pass.
  if (w.blob().size() % element != 0 || w.blob().size() / element != w.num_elements()) {
    return Invalid("blob length does not match num_elements");
  }
  if (w.architecture().empty()) return Invalid("missing architecture");
  if (Crc32(w.blob().data(), w.blob().size()) != w.checksum()) return Invalid("weights checksum mismatch");
  if (!(half ? AllFiniteHalves(w.blob()) : AllFiniteFloats(w.blob()))) return Invalid("non-finite parameter");
  return Status::Ok();
}

Status ValidateSampleRequest(const msg::SampleRequest& r, const BatchLimits& limits) {
  if (r.schema_version() != msg::WIRE_SCHEMA_VERSION) return Invalid(kBadSchema);
  if (r.learner_id().empty()) return Invalid("missing learner_id");
  if (r.batch_size() == 0 || r.batch_size() > limits.max_batch_size) return Invalid("bad batch_size");
  if (r.credits() == 0 || r.credits() > limits.max_credits) return Invalid("bad credits");
  return Status::Ok();
}

Status ValidateSampleBatch(const msg::SampleBatch& b, const SequenceLimits& limits,
                                const BatchLimits& batch_limits) {
  if (b.schema_version() != msg::WIRE_SCHEMA_VERSION) return Invalid(kBadSchema);
  if (b.learner_id().empty()) return Invalid("missing learner_id");
  const size_t n = b.keys().size();
  if (n == 0 || n > batch_limits.max_batch_size) return Invalid("bad batch size");
  if (b.probabilities().size() != n || b.importance_weights().size() != n || b.sequences().size() != n) {
    return Invalid("keys, probabilities, weights and sequences differ in length");
  }
  for (double w : b.importance_weights()) {
    if (!(w > 0.0 && w <= 1.0)) return Invalid("importance weight outside (0, 1]");
  }
  for (double p : b.probabilities()) {
    if (!(p > 0.0 && p <= 1.0)) return Invalid("probability outside (0, 1]");
  }
  if (b.table_size() == 0) return Invalid("zero table_size");
  for (const auto& s : b.sequences()) {
    if (Status r = ValidateSequence(s, limits); !r.ok()) return Invalid("sequence: " + r.message());
  }
  return Status::Ok();
}

Status ValidatePriorityUpdate(const msg::PriorityUpdate& u, const BatchLimits& limits) {
  if (u.schema_version() != msg::WIRE_SCHEMA_VERSION) return Invalid(kBadSchema);
  if (u.keys().size() != u.priorities().size()) return Invalid("keys and priorities differ in length");
  if (u.keys().size() > limits.max_batch_size) return Invalid("too many keys");
  for (double p : u.priorities()) {
    if (!std::isfinite(p) || p < 0) return Invalid("bad priority");
  }
  return Status::Ok();
}

Status ValidateEpisodeResult(const msg::EpisodeResult& r) {
  if (r.schema_version() != msg::EPISODE_RESULT_SCHEMA_VERSION) return Invalid(kBadSchema);
  if (!std::isfinite(r.episode_return())) return Invalid("non-finite return");
  if (r.termination() > kMaxTermination) return Invalid("unknown termination");
  return Status::Ok();
}

Status ValidateProcessStatus(const msg::ProcessStatus& s) {
  if (s.schema_version() != msg::WIRE_SCHEMA_VERSION) return Invalid(kBadSchema);
  if (s.role().empty() || s.instance().empty()) return Invalid("missing role or instance");
  for (const auto& c : s.counters()) {
    if (c.name().empty()) return Invalid("unnamed counter");
  }
  return Status::Ok();
}

Status ValidateCurriculum(const msg::Curriculum& c) {
  if (c.schema_version() != msg::WIRE_SCHEMA_VERSION) return Invalid(kBadSchema);
  if (c.level() > 1000) return Invalid("curriculum level out of range");
  if (!(c.success_rate() >= 0.0 && c.success_rate() <= 1.0)) return Invalid("success rate outside [0, 1]");
  return Status::Ok();
}

Status ValidateExperienceAcks(const msg::ExperienceAcks& a) {
  if (a.schema_version() != msg::WIRE_SCHEMA_VERSION) return Invalid(kBadSchema);
  if (a.acks().size() > kMaxAcknowledgedActors) return Invalid("more actors than " + std::to_string(kMaxAcknowledgedActors));
  std::vector<uint32_t> actors;
  actors.reserve(a.acks().size());
  for (const msg::ActorAck& ack : a.acks()) actors.push_back(ack.actor_id());
  std::sort(actors.begin(), actors.end());
  if (std::adjacent_find(actors.begin(), actors.end()) != actors.end()) return Invalid("an actor acknowledged twice");
  return Status::Ok();
}

namespace {

constexpr size_t kMaxConfigYamlBytes = 1 << 20;
constexpr uint32_t kMaxJoinActors = 256;

bool IsRunId(const std::string& id) {
  return !id.empty() && id.size() <= 64 && std::all_of(id.begin(), id.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_';
  });
}

}  // namespace

Status ValidateRunInvitation(const msg::RunInvitation& i) {
  if (i.schema_version() != msg::WIRE_SCHEMA_VERSION) return Invalid(kBadSchema);
  if (!IsRunId(i.run_id())) return Invalid("bad run id");
  if (i.config_yaml().empty() || i.config_yaml().size() > kMaxConfigYamlBytes) return Invalid("config missing or over 1 MB");
  if (i.actor_slots() > kMaxJoinActors || i.free_slots() > i.actor_slots()) return Invalid("actor slots out of range");
  return Status::Ok();
}

Status ValidateJoinRequest(const msg::JoinRequest& r) {
  if (r.schema_version() != msg::WIRE_SCHEMA_VERSION) return Invalid(kBadSchema);
  if (!IsRunId(r.run_id())) return Invalid("bad run id");
  if (r.host().empty() || r.host().size() > 255) return Invalid("bad host name");
  if (r.count() > kMaxJoinActors) return Invalid("more than 256 actors asked");
  return Status::Ok();
}

Status ValidateJoinGrant(const msg::JoinGrant& g) {
  if (g.schema_version() != msg::WIRE_SCHEMA_VERSION) return Invalid(kBadSchema);
  if (!IsRunId(g.run_id())) return Invalid("bad run id");
  if (g.num_actors() == 0 || g.num_actors() > kMaxJoinActors) return Invalid("ladder size out of range");
  for (uint32_t id : g.actor_ids()) {
    if (id >= g.num_actors()) return Invalid("actor id beyond the ladder");
  }
  if (g.actor_ids().empty() == g.refusal().empty()) return Invalid("neither actor ids nor a refusal, or both");
  return Status::Ok();
}

}  // namespace trackgym
