#pragma once
// BuildTrainingBatch: the learner's TrainingBatch from the sequences of a
// replay SampleBatch — frames decoded and converted as actors convert them
// (observation_tensors.h), sequences shorter than `length` padded (mask 0,
// discount 0, the last observation repeated), the stored LSTM state
// (zeros when a sequence carries none), IS weights from the server.
//
// Returns kInvalidArgument when a sequence does not fit the model (frame
// size, history frames ≠ frame_stack − 1, vector size, LSTM size, more steps
// than `length`), kDataLoss when a frame does not decode; `out` is then
// unspecified. Thread-safe; O(pixels).

#include <trackgym/msg/Sampling.h>

#include "trackgym/common/status.h"
#include "trackgym/learner/r2d2_learner.h"

namespace trackgym::learner {

Status BuildTrainingBatch(const msg::SampleBatch& batch, const policy::ModelConfig& model, int length,
                          TrainingBatch* out);

}  // namespace trackgym::learner
