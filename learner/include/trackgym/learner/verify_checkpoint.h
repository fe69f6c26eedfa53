#pragma once
// VerifyCheckpoint: whether a learner checkpoint can start a network of a
// given shape, without loading it (for a launcher that refuses a bad
// --init-from before anything starts). No LibTorch in this header; the call
// builds one network of `model` to compute its architecture signature.
// Thread-safe; reads and checks every file the checkpoint's MANIFEST lists.

#include <string>

#include "trackgym/common/status.h"
#include "trackgym/policy/model_config.h"

namespace trackgym::learner {

// kOk when `checkpoint` is complete and holds a network of shape `model`
// (presets applied, as learner::AlgorithmModel gives it); kInvalidArgument,
// naming both shapes, when it holds another; kDataLoss when it is incomplete
// or corrupt.
Status VerifyCheckpoint(const std::string& checkpoint, const policy::ModelConfig& model);

}  // namespace trackgym::learner
