#pragma once
// SequenceBuilder: cuts one actor's episodes into the fixed-length,
// overlapping sequences the replay server stores (msg::Sequence).
//
// A sequence of T steps starts every `period` steps (t = 0, P, 2P, ...) and
// is emitted once its last step's successor has been acted on; at the end of
// an episode one more sequence covers its last T steps (fewer if the episode
// is shorter) unless the last regular one already did. Each carries the LSTM
// state at its first observation, the K − 1 frames before it (copies of the
// first frame at the episode start), and an initial priority from the
// actor's own one-step TD errors over its learned steps (after burn-in), in
// the learner's units:
//   δ_t = s·r_t + γ·d_t·max_a Q(o_{t+1}, a) − Q(o_t, a_t)  (s: the learner's reward_scale),
//   with value rescaling  δ_t = h(s·r_t + γ·d_t·h⁻¹(max_a Q(o_{t+1}, a))) − Q(o_t, a_t),
//   priority = η·max|δ| + (1 − η)·mean|δ|.
//
// Per episode: Begin(); then per step Act() (Q-values and action for the
// newest observation) and Step() (its outcome). One thread; O(T) per step.

#include <trackgym/msg/Experience.h>

#include <cstdint>
#include <vector>

#include "trackgym/actor/observation_encoder.h"
#include "trackgym/common/wire_enums.h"

namespace trackgym::actor {

struct SequenceBuilderConfig {
  uint32_t actor_id = 0;
  int length = 12;           // T
  int period = 6;
  int history_frames = 3;    // frame_stack − 1
  int burn_in = 2;
  double gamma = 0.99;
  double reward_scale = 1.0;
  bool value_rescaling = false;  // the Q-values are h(return), as the learner's
  double rescaling_epsilon = 1e-3;
  double priority_eta = 0.9;
  bool use_rgb = true;
};

// The recurrent state before an observation, flattened (empty without LSTM).
struct FlatState {
  std::vector<float> h;
  std::vector<float> c;
};

class SequenceBuilder {
 public:
  explicit SequenceBuilder(const SequenceBuilderConfig& config);

  void Begin(uint64_t episode_id, EncodedObservation first, FlatState state);
  // Q-values of the newest observation, the action taken on it and the
  // weights it was chosen with. Returns the sequences now complete.
  std::vector<msg::Sequence> Act(const std::vector<float>& q_values, int action, uint64_t weights_version);
  // The outcome of the last action. `next_state`: the recurrent state before
  // `next`. When `end` is kTruncated, `next_q` must hold the Q-values of
  // `next` (bootstrap of the last TD error). Returns the sequences an episode
  // end completes (none otherwise).
  std::vector<msg::Sequence> Step(float reward, StepEnd end, EncodedObservation next, FlatState next_state,
                                  const std::vector<float>& next_q = {});

  int steps() const { return static_cast<int>(actions_.size()); }

 private:
  msg::Sequence Make(int start, int length);
  double Priority(int start, int length) const;

  SequenceBuilderConfig config_;
  uint64_t episode_id_ = 0;
  uint64_t weights_version_ = 0;
  // Per observation o_0 .. o_n.
  std::vector<EncodedObservation> observations_;
  std::vector<FlatState> states_;
  std::vector<float> max_q_;
  // Per step 0 .. n − 1.
  std::vector<uint8_t> actions_;
  std::vector<float> taken_q_;
  std::vector<float> rewards_;
  std::vector<uint8_t> ends_;
  int pending_action_ = 0;   // from Act(), recorded by Step()
  float pending_q_ = 0;
  int next_start_ = 0;       // start of the next regular sequence
  int covered_until_ = 0;    // steps before this are in an emitted sequence
  uint32_t emitted_ = 0;      // sequences of this episode so far
};

}  // namespace trackgym::actor
