#include "sample_messages.h"

#include <trackgym/msg/Common.h>

#include "trackgym/common/checksum.h"
#include "trackgym/common/frame_codec.h"
#include "trackgym/common/topics.h"

namespace trackgym::testing {

namespace {

class SplitMix64 {
 public:
  SplitMix64(uint64_t seed, uint64_t index) : state_(seed * 0x9E3779B97F4A7C15ULL + index) {}
  uint64_t Next() {
    uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  float Uniform(float lo, float hi) {
    return lo + (hi - lo) * static_cast<float>(Next() >> 40) / static_cast<float>(1 << 24);
  }

 private:
  uint64_t state_;
};

std::vector<msg::Frame> MakeFrames(SplitMix64& rng, size_t count, const FrameShape& shape,
                                   FrameCodec codec) {
  std::vector<msg::Frame> frames;
  std::vector<uint8_t> pixels(shape.bytes());
  for (size_t i = 0; i < count; ++i) {
    if (shape.dtype == FrameDtype::kFloat32) {
      auto* depth = reinterpret_cast<float*>(pixels.data());
      for (size_t p = 0; p < pixels.size() / 4; ++p) depth[p] = rng.Uniform(0.1f, 100.0f);
    } else {
      for (auto& b : pixels) b = static_cast<uint8_t>(rng.Next());
    }
    frames.push_back(EncodeFrame(pixels.data(), shape, codec));
  }
  return frames;
}

}  // namespace

ModelContract SampleModelContract() {
  const SequenceShape shape;
  ModelContract c;
  c.height = shape.height;
  c.width = shape.width;
  c.history_frames = shape.history_frames;
  c.vector_dim = 10;
  c.lstm_size = 16;
  c.max_steps = shape.num_steps;
  c.num_actions = 6;
  return c;
}

msg::Sequence MakeSequence(uint64_t seed, uint64_t index, const SequenceShape& shape) {
  SplitMix64 rng(seed, index);
  msg::Sequence s;
  s.schema_version(msg::WIRE_SCHEMA_VERSION);
  s.actor_id(static_cast<uint32_t>(seed % 1000));
  s.episode_id(index / 10);
  s.sequence_index(static_cast<uint32_t>(index % 10));
  s.first_step(static_cast<uint32_t>((index % 10) * shape.num_steps));
  s.num_steps(shape.num_steps);
  s.history_frames(shape.history_frames);
  s.weights_version(index / 3);
  for (int i = 0; i < 16; ++i) {
    s.lstm_h().push_back(rng.Uniform(-1, 1));
    s.lstm_c().push_back(rng.Uniform(-1, 1));
  }
  const size_t frames = shape.history_frames + shape.num_steps + 1;
  const FrameCodec codec = shape.zstd ? FrameCodec::kZstd : FrameCodec::kRaw;
  s.depth_frames(MakeFrames(rng, frames, {shape.height, shape.width, 1, FrameDtype::kUint8}, codec));
  if (shape.rgb) {
    s.rgb_frames(MakeFrames(rng, frames, {shape.height, shape.width, 3, FrameDtype::kUint8}, codec));
  }
  s.vector_dim(10);
  for (size_t i = 0; i < (shape.num_steps + 1) * 10; ++i) s.vector_obs().push_back(rng.Uniform(-5, 5));
  for (uint32_t t = 0; t < shape.num_steps; ++t) {
    s.actions().push_back(static_cast<uint8_t>(rng.Next() % 6));
    s.rewards().push_back(rng.Uniform(-3, 2));
    const bool last = t + 1 == shape.num_steps && index % 2 == 1;
    s.discounts().push_back(last ? 0.0f : 0.99f);
    s.step_end().push_back(last ? 1 : 0);
  }
  s.initial_priority(rng.Uniform(0, 10));
  return s;
}

msg::Weights MakeWeights(uint64_t seed, uint64_t version, size_t num_floats) {
  SplitMix64 rng(seed, version);
  std::vector<float> values(num_floats);
  for (auto& v : values) v = rng.Uniform(-0.1f, 0.1f);
  msg::Weights w;
  w.schema_version(msg::WIRE_SCHEMA_VERSION);
  w.version(version);
  w.learner_step(version * 100);
  w.publish_time_ns(rng.Next());
  w.learner_incarnation(seed + 1);
  w.architecture("test-net/" + std::to_string(num_floats));
  w.dtype(0);
  w.num_elements(num_floats);
  w.blob().resize(num_floats * sizeof(float));
  std::memcpy(w.blob().data(), values.data(), w.blob().size());
  w.checksum(Crc32(w.blob().data(), w.blob().size()));
  return w;
}

msg::SampleRequest MakeSampleRequest(uint64_t seed, uint64_t index) {
  msg::SampleRequest r;
  r.schema_version(msg::WIRE_SCHEMA_VERSION);
  r.learner_id("learner-" + std::to_string(seed));
  r.request_id(index);
  r.batch_size(32);
  r.credits(static_cast<uint32_t>(1 + index % 4));
  return r;
}

msg::SampleBatch MakeSampleBatch(uint64_t seed, uint64_t index, uint32_t batch_size) {
  SplitMix64 rng(seed, index);
  msg::SampleBatch b;
  b.schema_version(msg::WIRE_SCHEMA_VERSION);
  b.learner_id("learner-" + std::to_string(seed));
  b.request_id(index);
  b.table_size(1000 + index);
  for (uint32_t i = 0; i < batch_size; ++i) {
    b.keys().push_back(rng.Next());
    b.probabilities().push_back(0.0001 + 0.001 * rng.Uniform(0, 1));
    b.importance_weights().push_back(0.5 + 0.5 * rng.Uniform(0, 1));
    b.sequences().push_back(MakeSequence(seed, index * batch_size + i));
  }
  return b;
}

msg::PriorityUpdate MakePriorityUpdate(uint64_t seed, uint64_t index, uint32_t count) {
  SplitMix64 rng(seed, index);
  msg::PriorityUpdate u;
  u.schema_version(msg::WIRE_SCHEMA_VERSION);
  u.learner_id("learner-" + std::to_string(seed));
  for (uint32_t i = 0; i < count; ++i) {
    u.keys().push_back(rng.Next());
    u.priorities().push_back(rng.Uniform(0, 5));
  }
  return u;
}

msg::EpisodeResult MakeEpisodeResult(uint64_t seed, uint64_t index) {
  SplitMix64 rng(seed, index);
  msg::EpisodeResult r;
  r.schema_version(msg::EPISODE_RESULT_SCHEMA_VERSION);
  r.actor_id(static_cast<uint32_t>(seed % 100));
  r.episode_id(index);
  r.episode_return(rng.Uniform(-300, 100));
  r.steps(static_cast<uint32_t>(rng.Next() % 500));
  r.success(index % 3 == 0);
  r.termination(static_cast<uint8_t>(1 + index % 5));
  r.weights_version(index / 2);
  r.curriculum_level(static_cast<uint32_t>(index % 4));
  r.target_hovered(index % 5 == 0);
  return r;
}

msg::ProcessStatus MakeProcessStatus(uint64_t seed, uint64_t index) {
  SplitMix64 rng(seed, index);
  msg::ProcessStatus s;
  s.schema_version(msg::WIRE_SCHEMA_VERSION);
  s.role("actor");
  s.instance("actor-" + std::to_string(seed));
  s.host("localhost");
  s.pid(static_cast<uint32_t>(1000 + seed));
  s.uptime_s(static_cast<double>(index) * 1.5);
  for (int i = 0; i < 5; ++i) {
    msg::Counter c;
    c.name("counter_" + std::to_string(i));
    c.value(rng.Uniform(0, 1e6));
    s.counters().push_back(c);
  }
  return s;
}

msg::Curriculum MakeCurriculum(uint64_t seed, uint64_t index) {
  SplitMix64 rng(seed, index);
  msg::Curriculum c;
  c.schema_version(msg::WIRE_SCHEMA_VERSION);
  c.level(static_cast<uint32_t>(index % 7));
  c.success_rate(rng.Uniform(0, 1));
  c.episodes(rng.Next() % 100000);
  return c;
}

msg::ExperienceAcks MakeExperienceAcks(uint64_t seed, uint64_t index) {
  SplitMix64 rng(seed, index);
  msg::ExperienceAcks a;
  a.schema_version(msg::WIRE_SCHEMA_VERSION);
  a.server_incarnation(rng.Next() | 1);
  for (uint32_t actor = 0; actor < 1 + index % 4; ++actor) {
    msg::ActorAck ack;
    ack.actor_id(actor);
    ack.episode_id(rng.Next());
    ack.sequence_index(static_cast<uint32_t>(rng.Next() % 100));
    a.acks().push_back(ack);
  }
  return a;
}

msg::RunInvitation MakeRunInvitation(uint64_t seed, uint64_t index) {
  SplitMix64 rng(seed, index);
  msg::RunInvitation i;
  i.schema_version(msg::WIRE_SCHEMA_VERSION);
  i.run_id("run-" + std::to_string(index));
  i.server_host("server-" + std::to_string(seed));
  i.config_yaml("transport:\n  domain_id: " + std::to_string(rng.Next() % 200) + "\n");
  i.ended(index % 2 == 1);
  i.actor_slots(6);
  i.free_slots(static_cast<uint32_t>(index % 7));
  return i;
}

msg::JoinRequest MakeJoinRequest(uint64_t seed, uint64_t index) {
  SplitMix64 rng(seed, index);
  msg::JoinRequest r;
  r.schema_version(msg::WIRE_SCHEMA_VERSION);
  r.run_id("run-" + std::to_string(seed));
  r.request_id(rng.Next());
  r.host("host-" + std::to_string(index));
  r.count(static_cast<uint32_t>(1 + index % 4));
  return r;
}

msg::JoinGrant MakeJoinGrant(uint64_t seed, uint64_t index) {
  SplitMix64 rng(seed, index);
  msg::JoinGrant g;
  g.schema_version(msg::WIRE_SCHEMA_VERSION);
  g.run_id("run-" + std::to_string(seed));
  g.request_id(rng.Next());
  g.num_actors(8);
  g.actor_ids({static_cast<uint32_t>(2 + index % 3), static_cast<uint32_t>(5 + index % 3)});
  return g;
}

}  // namespace trackgym::testing
